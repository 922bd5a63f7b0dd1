#include "core/geometry/trajectory.hpp"

#include <algorithm>
#include <string>

#include "core/common/error.hpp"

namespace dynalabel {

Trajectory::Trajectory(std::vector<StampedPose> poses) : poses_(std::move(poses)) {
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    if (poses_[i].stamp_ns <= poses_[i - 1].stamp_ns)
      fail("trajectory stamps must increase strictly (pose " + std::to_string(i) + ")");
  }
}

std::optional<Pose> Trajectory::at(std::int64_t stamp_ns, std::int64_t max_extrapolation_ns) const {
  if (poses_.empty()) return std::nullopt;
  if (poses_.size() == 1) {
    const auto gap = std::abs(stamp_ns - poses_.front().stamp_ns);
    if (gap > max_extrapolation_ns) return std::nullopt;
    return poses_.front().pose;
  }
  if (stamp_ns < poses_.front().stamp_ns - max_extrapolation_ns ||
      stamp_ns > poses_.back().stamp_ns + max_extrapolation_ns)
    return std::nullopt;
  auto upper =
      std::upper_bound(poses_.begin(), poses_.end(), stamp_ns,
                       [](std::int64_t t, const StampedPose& p) { return t < p.stamp_ns; });
  if (upper == poses_.begin()) ++upper;
  if (upper == poses_.end()) --upper;
  const StampedPose& b = *upper;
  const StampedPose& a = *(upper - 1);
  const double alpha =
      static_cast<double>(stamp_ns - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  return interpolate(a.pose, b.pose, alpha);
}

Trajectory Trajectory::extendedTo(std::int64_t first_ns, std::int64_t last_ns) const {
  if (poses_.empty()) fail("cannot extend an empty trajectory");
  std::vector<StampedPose> poses = poses_;
  if (first_ns < firstStamp())
    poses.insert(poses.begin(), {first_ns, *at(first_ns, firstStamp() - first_ns)});
  if (last_ns > lastStamp()) poses.push_back({last_ns, *at(last_ns, last_ns - lastStamp())});
  return Trajectory(std::move(poses));
}

}  // namespace dynalabel
