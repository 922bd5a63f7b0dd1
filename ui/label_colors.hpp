#pragma once
// Per-point colours shared by the range image and the 3D view, so both show the same thing.
#include <cstdint>
#include <vector>

#include <QColor>
#include <QString>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"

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

/// Colours of every point for `mode`. Labels blend the class colour over the intensity.
std::vector<Rgb> colorize(ColorMode mode, const ColorInputs& in);
Rgb colorOfPoint(ColorMode mode, const ColorInputs& in, std::size_t i, float intensity_scale,
                 float z_lo, float z_hi);
/// The scale that maps this scan's intensities to 0..1 (its 99th percentile).
float intensityScale(const Scan& scan);

Rgb labelColor(Label label);
QColor toQColor(Rgb c);
/// Name of a class id for display ("moving", "person", ...).
QString className(std::uint16_t id);

}  // namespace dynalabel::ui
