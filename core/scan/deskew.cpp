#include "core/scan/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel {
namespace {

// Poses are sampled at this many instants across the sweep; the nearest sample is used per
// point. At 0.1 s sweeps that is 0.1 ms apart: < 0.3 mm at 3 m/s.
constexpr int kSamples = 1024;
// Per-point times are float32 seconds: a sweep's first or last point may fall a few microseconds
// outside the span the trajectory was extended to cover.
constexpr std::int64_t kTimeRounding_ns = 1'000'000;

void deskewWith(Scan& scan, const std::function<Pose(std::int64_t)>& pose_at) {
  if (scan.empty()) return;
  const auto [tmin_it, tmax_it] = std::minmax_element(scan.time.begin(), scan.time.end());
  const double tmin = *tmin_it;
  const double tmax = *tmax_it;
  if (tmax - tmin < 1e-9) return;
  const Pose reference_inverse = pose_at(scan.stamp_ns).inverse();
  std::vector<Eigen::Matrix3f> rotation(kSamples);
  std::vector<Eigen::Vector3f> translation(kSamples);
  const double step = (tmax - tmin) / (kSamples - 1);
  for (int k = 0; k < kSamples; ++k) {
    const auto t = scan.stamp_ns + static_cast<std::int64_t>(std::llround((tmin + k * step) * 1e9));
    const Pose relative = reference_inverse * pose_at(t);
    rotation[k] = relative.linear().cast<float>();
    translation[k] = relative.translation().cast<float>();
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i)) continue;
    const int k =
        std::clamp(static_cast<int>(std::lround((scan.time[i] - tmin) / step)), 0, kSamples - 1);
    scan.xyz[i] = rotation[k] * scan.xyz[i] + translation[k];
  }
}

}  // namespace

void deskew(Scan& scan, const Trajectory& trajectory) {
  if (scan.empty()) return;
  const auto [tmin_it, tmax_it] = std::minmax_element(scan.time.begin(), scan.time.end());
  for (double t : {0.0, static_cast<double>(*tmin_it), static_cast<double>(*tmax_it)}) {
    const auto stamp = scan.stamp_ns + static_cast<std::int64_t>(std::llround(t * 1e9));
    if (!trajectory.at(stamp, kTimeRounding_ns))
      fail("no pose at " + std::to_string(static_cast<double>(stamp) * 1e-9) +
           " s, inside the sweep stamped " +
           std::to_string(static_cast<double>(scan.stamp_ns) * 1e-9) +
           " s: the trajectory covers " +
           (trajectory.empty()
                ? std::string("nothing")
                : std::to_string(static_cast<double>(trajectory.firstStamp()) * 1e-9) + " to " +
                      std::to_string(static_cast<double>(trajectory.lastStamp()) * 1e-9) + " s"));
  }
  deskewWith(scan, [&](std::int64_t t) { return *trajectory.at(t, kTimeRounding_ns); });
}

void deskewBetween(Scan& scan, std::int64_t t0_ns, const Pose& pose0, std::int64_t t1_ns,
                   const Pose& pose1) {
  if (t1_ns == t0_ns) fail("deskewBetween needs two different times");
  deskewWith(scan, [&](std::int64_t t) {
    return interpolate(pose0, pose1,
                       static_cast<double>(t - t0_ns) / static_cast<double>(t1_ns - t0_ns));
  });
}

}  // namespace dynalabel
