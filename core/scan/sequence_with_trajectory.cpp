#include "core/scan/sequence_with_trajectory.hpp"

#include "core/common/error.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel {

SequenceWithTrajectory::SequenceWithTrajectory(const Sequence& base, Trajectory trajectory)
    : base_(base), trajectory_(coverSweeps(trajectory, base)), info_(base.info()) {
  info_.has_poses = !trajectory_.empty();
}

Scan SequenceWithTrajectory::readScan(std::size_t i) const {
  Scan scan = base_.readScan(i);
  const auto pose = trajectory_.at(scan.stamp_ns);
  if (!pose) fail("no pose for scan " + std::to_string(i) + " in the replacement trajectory");
  scan.pose = *pose;
  return scan;
}

}  // namespace dynalabel
