#include "ui/label_colors.hpp"

#include <algorithm>
#include <cmath>

#include "core/scan/label_table.hpp"

namespace dynalabel::ui {
namespace {

Rgb gray(float v) {
  const auto g = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f);
  return {g, g, g};
}

/// A perceptually ordered ramp (dark blue, cyan, yellow, red) for range and height.
Rgb ramp(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float stops[5][3] = {{0.05f, 0.05f, 0.35f},
                             {0.0f, 0.55f, 0.85f},
                             {0.2f, 0.8f, 0.3f},
                             {0.95f, 0.85f, 0.1f},
                             {0.85f, 0.1f, 0.1f}};
  const float x = t * 4.0f;
  const int k = std::min(3, static_cast<int>(x));
  const float a = x - static_cast<float>(k);
  Rgb c;
  c.r = static_cast<std::uint8_t>(255.0f * ((1 - a) * stops[k][0] + a * stops[k + 1][0]));
  c.g = static_cast<std::uint8_t>(255.0f * ((1 - a) * stops[k][1] + a * stops[k + 1][1]));
  c.b = static_cast<std::uint8_t>(255.0f * ((1 - a) * stops[k][2] + a * stops[k + 1][2]));
  return c;
}

Rgb blend(Rgb a, Rgb b, float t) {
  return {static_cast<std::uint8_t>(a.r * (1 - t) + b.r * t),
          static_cast<std::uint8_t>(a.g * (1 - t) + b.g * t),
          static_cast<std::uint8_t>(a.b * (1 - t) + b.b * t)};
}

}  // namespace

Rgb labelColor(Label l) {
  const auto c = LabelTable::builtin().color(label::classOf(l));
  return {c[0], c[1], c[2]};
}

QColor toQColor(Rgb c) {
  return QColor(c.r, c.g, c.b);
}

double uncertainShare(const std::vector<std::uint8_t>& probability) {
  if (probability.empty()) return 0.0;
  std::size_t unsure = 0;
  for (const std::uint8_t p : probability) unsure += (p >= 64 && p <= 191) ? 1 : 0;
  return static_cast<double>(unsure) / static_cast<double>(probability.size());
}

std::pair<float, float> heightWindow(float sensor_z) {
  return {sensor_z - 2.0f, sensor_z + 3.0f};
}

Rgb rampColor(float t) {
  return ramp(t);
}

Rgb probabilityColor(float t) {
  // Sure static blue-grey, unsure yellow, sure moving red.
  const Rgb unsure{250, 215, 40};
  return t < 0.5f ? blend(Rgb{70, 95, 150}, unsure, 2.0f * t)
                  : blend(unsure, Rgb{230, 40, 40}, 2.0f * (t - 0.5f));
}

float intensityScale(const Scan& scan) {
  std::vector<float> v;
  for (std::size_t i = 0; i < scan.size(); i += 7)
    if (scan.hasReturn(i)) v.push_back(scan.intensity[i]);
  if (v.empty()) return 1.0f;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() * 99 / 100), v.end());
  return std::max(1e-6f, v[v.size() * 99 / 100]);
}

Rgb colorOfPoint(ColorMode mode, const ColorInputs& in, std::size_t i, float intensity_scale,
                 float z_lo, float z_hi) {
  const Scan& s = *in.scan;
  const Rgb base = gray(0.15f + 0.85f * std::sqrt(s.intensity[i] / intensity_scale));
  switch (mode) {
    case ColorMode::Intensity:
      return base;
    case ColorMode::Range:
      return ramp(s.range(i) / kRangeColourEnd);
    case ColorMode::Height: {
      const float z = in.world ? (*in.world)[i].z() : s.xyz[i].z();
      return ramp((z - z_lo) / std::max(1e-3f, z_hi - z_lo));
    }
    case ColorMode::Labels: {
      if (!in.labels || i >= in.labels->size()) return base;
      const Label l = (*in.labels)[i];
      const std::uint16_t cls = label::classOf(l);
      if (cls == label::kUnlabeled) return base;
      if (cls == label::kStatic) return blend(base, Rgb{150, 150, 160}, 0.3f);
      return blend(base, labelColor(l), 0.85f);
    }
    case ColorMode::Probability: {
      if (!in.probability || i >= in.probability->size()) return base;
      return probabilityColor(static_cast<float>((*in.probability)[i]) / 255.0f);
    }
    case ColorMode::Difference: {
      if (!in.labels || !in.compare || i >= in.labels->size() || i >= in.compare->size())
        return base;
      const bool a = label::isMoving((*in.labels)[i]), b = label::isMoving((*in.compare)[i]);
      if (a && b) return Rgb{200, 60, 200};  // moving in both
      if (a) return Rgb{230, 40, 40};        // only in the shown set
      if (b) return Rgb{40, 120, 240};       // only in the compared set
      return blend(base, Rgb{0, 0, 0}, 0.3f);
    }
  }
  return base;
}

}  // namespace dynalabel::ui
