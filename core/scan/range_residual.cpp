#include "core/scan/range_residual.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel {
namespace {

/// The pixel of each point of `scan` (-1 without a return).
std::vector<int> pixelsOf(const Scan& scan, const SensorModel& sensor) {
  std::vector<int> pixels(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) pixels[i] = sensor.pixelOf(scan.xyz[i]);
  return pixels;
}

constexpr float kNone = std::numeric_limits<float>::infinity();

/// The lowest and highest of the z-buffer's ranges in `pixel` and the eight around it (the
/// azimuth wraps around, the rings end); `pixel` itself holds one.
std::pair<float, float> spanAround(const std::vector<float>& nearest, int pixel,
                                   const SensorModel& sensor) {
  const int ring = pixel / sensor.columns;
  const int column = pixel % sensor.columns;
  float low = nearest[static_cast<std::size_t>(pixel)];
  float high = low;
  for (int r = std::max(0, ring - 1); r <= std::min(sensor.rings - 1, ring + 1); ++r) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int c = (column + dc + sensor.columns) % sensor.columns;
      const float range = nearest[static_cast<std::size_t>(r) * sensor.columns + c];
      if (range == kNone) continue;
      low = std::min(low, range);
      high = std::max(high, range);
    }
  }
  return {low, high};
}

/// The residual channels of `current` against `previous` by `form` (PixelAndSpan: two from one
/// z-buffer), with the current scan's pixels computed once for all earlier scans. `error` is
/// applied after the poses' motion (identity: the poses as they are).
RangeResiduals residualsAgainst(const Scan& current, const std::vector<int>& current_pixels,
                                const Scan& previous, const SensorModel& sensor, ResidualForm form,
                                const Eigen::Isometry3f& error = Eigen::Isometry3f::Identity()) {
  // The nearest range of `previous` per pixel of the current frame (a z-buffer).
  std::vector<float> nearest(static_cast<std::size_t>(sensor.rings) * sensor.columns, kNone);
  const Eigen::Isometry3f to_current =
      error * (current.pose.inverse() * previous.pose).cast<float>();
  for (std::size_t i = 0; i < previous.size(); ++i) {
    if (!previous.hasReturn(i)) continue;
    const Eigen::Vector3f p = to_current * previous.xyz[i];
    const int pixel = sensor.pixelOf(p);
    if (pixel < 0) continue;
    float& slot = nearest[static_cast<std::size_t>(pixel)];
    slot = std::min(slot, p.norm());
  }
  const bool by_pixel = form != ResidualForm::Span;
  const bool by_span = form != ResidualForm::Pixel;
  RangeResiduals out;
  std::vector<float>* pixel_channel = nullptr;
  std::vector<float>* span_channel = nullptr;
  out.reserve(2);  // the channels' pointers stay valid
  if (by_pixel) pixel_channel = &out.emplace_back(current.size(), 0.0f);
  if (by_span) span_channel = &out.emplace_back(current.size(), 0.0f);
  for (std::size_t i = 0; i < current.size(); ++i) {
    if (current_pixels[i] < 0) continue;
    const int pixel = current_pixels[i];
    const float there = nearest[static_cast<std::size_t>(pixel)];
    if (there == kNone) continue;
    const float r = current.xyz[i].norm();
    // r's distance to [low, high], relative to r, at most 1.
    const auto outside = [r](float low, float high) {
      return std::min(1.0f, std::max({0.0f, low - r, r - high}) / r);
    };
    if (pixel_channel) (*pixel_channel)[i] = outside(there, there);
    if (span_channel) {
      const auto [low, high] = spanAround(nearest, pixel, sensor);
      (*span_channel)[i] = outside(low, high);
    }
  }
  return out;
}

/// Each form's name (in files and on the command line) and its words in messages.
struct ResidualFormName {
  ResidualForm form;
  const char* name;
  const char* words;
};
constexpr ResidualFormName kResidualFormNames[] = {
    {ResidualForm::Pixel, "pixel", "the pixel's residuals"},
    {ResidualForm::Span, "span", "the span's residuals"},
    {ResidualForm::PixelAndSpan, "both", "the pixel's and the span's residuals"},
};

const ResidualFormName& nameOf(ResidualForm form) {
  for (const ResidualFormName& entry : kResidualFormNames) {
    if (entry.form == form) return entry;
  }
  return kResidualFormNames[0];  // unreachable for a valid enum value
}

}  // namespace

const char* toString(ResidualForm form) {
  return nameOf(form).name;
}

std::string describe(ResidualForm form) {
  return nameOf(form).words;
}

ResidualForm parseResidualForm(const std::string& name) {
  for (const ResidualFormName& entry : kResidualFormNames) {
    if (name == entry.name) return entry.form;
  }
  fail("unknown residual form '" + name + "' (pixel, span or both)");
}

std::vector<float> rangeResiduals(const Scan& current, const Scan& previous,
                                  const SensorModel& sensor, ResidualForm form) {
  return residualsAgainst(current, pixelsOf(current, sensor), previous, sensor, form).front();
}

std::size_t residualChannels(std::size_t offsets, ResidualForm form) {
  return form == ResidualForm::PixelAndSpan ? 2 * offsets : offsets;
}

void checkResidualOffsets(const std::vector<int>& offsets) {
  for (const int offset : offsets)
    if (offset < 1) fail("residual offsets count scans back and must be positive");
}

SequenceResiduals::SequenceResiduals(const Sequence& sequence, std::vector<int> offsets,
                                     ResidualForm form, PoseNoise noise)
    : sequence_(sequence), offsets_(std::move(offsets)), form_(form), noise_(noise) {
  checkResidualOffsets(offsets_);
  if (!(noise_.translation_m >= 0.0 && noise_.rotation_deg >= 0.0))
    fail("pose noise deviations must not be negative");
  if (!offsets_.empty() && sequence.trajectory().empty())
    failInFile(sequence.info().path,
               "has no poses; residuals against earlier scans need them (import the poses, or "
               "use a model without residuals)");
}

Scan SequenceResiduals::deskewed(Scan scan) const {
  deskew(scan, sequence_.trajectory());
  return scan;
}

const Scan* SequenceResiduals::deskewedScan(std::size_t index) const {
  const auto it = kept_.find(index);
  return it == kept_.end() ? nullptr : &it->second;
}

Eigen::Isometry3f SequenceResiduals::poseError(std::size_t index, int offset) const {
  Eigen::Isometry3f error = Eigen::Isometry3f::Identity();
  if (!noise_.any()) return error;
  // One draw per scan and offset, whatever order the scans are read in.
  std::seed_seq seeds{static_cast<std::uint32_t>(noise_.seed),
                      static_cast<std::uint32_t>(noise_.seed >> 32),
                      static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(offset)};
  std::mt19937 rng(seeds);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const float rotation = static_cast<float>(noise_.rotation_deg * 3.14159265358979323846 / 180.0);
  const float translation = static_cast<float>(noise_.translation_m);
  Eigen::Vector3f axis_angle, shift;
  for (int k = 0; k < 3; ++k) axis_angle[k] = rotation * normal(rng);
  for (int k = 0; k < 3; ++k) shift[k] = translation * normal(rng);
  if (axis_angle.norm() > 0.0f)
    error.rotate(Eigen::AngleAxisf(axis_angle.norm(), axis_angle.normalized()));
  error.pretranslate(shift);
  return error;
}

RangeResiduals SequenceResiduals::of(std::size_t index, const Scan& current) {
  RangeResiduals out;
  if (offsets_.empty()) return out;
  Scan here = deskewed(current);
  const std::size_t reach =
      static_cast<std::size_t>(*std::max_element(offsets_.begin(), offsets_.end()));
  // Forget scans no later scan needs (the map is ordered by index).
  while (!kept_.empty() && kept_.begin()->first + reach < index) kept_.erase(kept_.begin());
  std::vector<const Scan*> earlier_scans;
  for (const int offset : offsets_) {
    const auto back = static_cast<std::size_t>(offset);
    const std::size_t earlier = index >= back ? index - back : 0;
    if (earlier == index) {
      earlier_scans.push_back(nullptr);  // the first scan: no residual
      continue;
    }
    auto it = kept_.find(earlier);
    if (it == kept_.end()) it = kept_.emplace(earlier, deskewed(sequence_.readScan(earlier))).first;
    earlier_scans.push_back(&it->second);
  }
  const std::vector<int> pixels = pixelsOf(here, sequence_.sensor());
  const std::size_t per_scan = residualChannels(1, form_);
  out.resize(offsets_.size() * per_scan);
  parallelFor(offsets_.size(), 0, [&](std::size_t k) {
    RangeResiduals channels =
        earlier_scans[k] ? residualsAgainst(here, pixels, *earlier_scans[k], sequence_.sensor(),
                                            form_, poseError(index, offsets_[k]))
                         : RangeResiduals(per_scan, std::vector<float>(here.size(), 0.0f));
    for (std::size_t j = 0; j < per_scan; ++j) out[k * per_scan + j] = std::move(channels[j]);
  });
  kept_.insert_or_assign(index, std::move(here));
  return out;
}

}  // namespace dynalabel
