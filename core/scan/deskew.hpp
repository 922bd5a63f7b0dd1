#pragma once
// Motion undistortion (the paper's input step): every point is re-expressed in the sensor frame
// at the scan stamp, using the sensor pose at the point's own time, linearly interpolated
// between the closest trajectory poses.
#include "core/geometry/trajectory.hpp"

namespace dynalabel {

struct Scan;

/// Deskews `scan` in place. Throws Error when the trajectory does not cover the sweep.
void deskew(Scan& scan, const Trajectory& trajectory);

/// Deskews with a constant-velocity motion given by the poses at two times.
void deskewBetween(Scan& scan, std::int64_t t0_ns, const Pose& pose0, std::int64_t t1_ns,
                   const Pose& pose1);

}  // namespace dynalabel
