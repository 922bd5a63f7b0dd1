#pragma once
// Poses for every sweep. A sweep spans one revolution around its stamp (from the stamp for
// Ouster, around it for KITTI), so the first and last sweeps reach past the first and last
// poses of a trajectory that has one pose per scan. Readers extend such a trajectory by at most
// one sweep period, at the constant velocity of the nearest interval, and say so.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/trajectory.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel {

/// The time span of sweep `stamp_ns` (nanoseconds): [stamp + column-0 time, + one period].
std::pair<std::int64_t, std::int64_t> sweepSpan(std::int64_t stamp_ns, const SensorModel& sensor);

/// `trajectory`, extended at either end by at most one sweep period so that every sweep of
/// `stamps` has poses; appends one note to `notes` when it extended. Throws Error naming the
/// first scan (`scan_name(i)`) whose sweep is still not covered.
Trajectory coverSweeps(const Trajectory& trajectory, const std::vector<std::int64_t>& stamps,
                       const SensorModel& sensor,
                       const std::function<std::string(std::size_t)>& scan_name,
                       std::vector<std::string>& notes);

class Sequence;
/// The same for poses estimated at the scans of `sequence` (refined poses, odometry): scans are
/// named by index, and the note is dropped (the sequence's reader has said it once).
Trajectory coverSweeps(const Trajectory& trajectory, const Sequence& sequence);

}  // namespace dynalabel
