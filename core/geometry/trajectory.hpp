#pragma once
// A time-ordered list of poses with interpolation at arbitrary times.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/pose.hpp"

namespace dynalabel {

struct StampedPose {
  std::int64_t stamp_ns = 0;
  Pose pose = Pose::Identity();
};

class Trajectory {
 public:
  Trajectory() = default;
  /// Poses must have strictly increasing stamps (throws Error otherwise).
  explicit Trajectory(std::vector<StampedPose> poses);

  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  const std::vector<StampedPose>& poses() const { return poses_; }
  const StampedPose& operator[](std::size_t i) const { return poses_[i]; }

  std::int64_t firstStamp() const { return poses_.front().stamp_ns; }
  std::int64_t lastStamp() const { return poses_.back().stamp_ns; }

  /// Pose at `stamp_ns`, interpolated between the two nearest poses. Beyond either end it
  /// extrapolates at constant velocity for at most `max_extrapolation_ns` (none by default:
  /// readers extend a trajectory explicitly, see extendedTo); further out, or for an empty
  /// trajectory, there is no pose.
  std::optional<Pose> at(std::int64_t stamp_ns, std::int64_t max_extrapolation_ns = 0) const;

  /// A copy reaching back to `first_ns` and on to `last_ns`: where they lie outside, a pose is
  /// added at that end, extrapolated at the constant velocity of the nearest interval (a single
  /// pose stays where it is). Throws Error on an empty trajectory.
  Trajectory extendedTo(std::int64_t first_ns, std::int64_t last_ns) const;

 private:
  std::vector<StampedPose> poses_;
};

}  // namespace dynalabel
