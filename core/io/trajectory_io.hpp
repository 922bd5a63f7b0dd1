#pragma once
// Trajectory files: KITTI (3x4 matrices, one per line, stamps kept elsewhere) and TUM
// ("stamp tx ty tz qx qy qz qw", stamp in seconds), as read by evo and the KITTI tools.
#include <string>
#include <string_view>

#include "core/geometry/trajectory.hpp"

namespace dynalabel::io {

enum class TrajectoryFormat { Kitti, Tum };

Trajectory parseTumTrajectory(std::string_view text, const std::string& name);
std::string formatTumTrajectory(const Trajectory& trajectory);

/// Reads a trajectory file; KITTI files get stamps 0, 0.1 s, 0.2 s, ... unless `stamps_ns` is
/// given (one per pose).
Trajectory readTrajectory(const std::string& path, TrajectoryFormat format,
                          const std::vector<std::int64_t>& stamps_ns = {});
void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format);

/// Chooses the format from the file name (.tum, .txt = KITTI) or content (8 vs 12 columns).
TrajectoryFormat guessTrajectoryFormat(const std::string& path);

// Format for a file about to be written: TUM for ".tum", KITTI otherwise.
TrajectoryFormat outputTrajectoryFormat(const std::string& path);
TrajectoryFormat parseTrajectoryFormat(std::string_view name);

}  // namespace dynalabel::io
