#pragma once
// Per-point colours shared by the range image and the 3D view, so both show the same thing.
#include <cstdint>
#include <utility>
#include <vector>

#include <QColor>
#include <QString>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"
#include "ui/class_names.hpp"

namespace dynalabel::ui {

enum class ColorMode { Labels, Intensity, Range, Height, Difference, Probability };

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct ColorInputs {
  const Scan* scan = nullptr;
  const std::vector<Eigen::Vector3f>* world = nullptr;  ///< for height
  const Labels* labels = nullptr;
  const Labels* compare = nullptr;  ///< the other set, for Difference
  /// A model set's moving probability x 255 per point, for Probability.
  const std::vector<std::uint8_t>* probability = nullptr;
};

/// Share of points whose moving probability (x 255) lies between 0.25 and 0.75: where a model
/// is unsure and an annotator should look first.
double uncertainShare(const std::vector<std::uint8_t>& probability);

/// The colour of point i for `mode`. Labels blend the class colour over the intensity; heights
/// between z_lo and z_hi span the ramp.
Rgb colorOfPoint(ColorMode mode, const ColorInputs& in, std::size_t i, float intensity_scale,
                 float z_lo, float z_hi);
/// The scale that maps this scan's intensities to 0..1 (its 99th percentile).
float intensityScale(const Scan& scan);
/// Heights are coloured from 2 m below to 3 m above the sensor, in both views.
std::pair<float, float> heightWindow(float sensor_z);
/// The far end of the range colours, in metres.
constexpr float kRangeColourEnd = 40.0f;
/// The colours of the ramps used for range, height and probability, for legends: t in 0..1.
Rgb rampColor(float t);
Rgb probabilityColor(float p);

Rgb labelColor(Label label);
QColor toQColor(Rgb c);

}  // namespace dynalabel::ui
