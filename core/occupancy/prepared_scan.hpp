#pragma once
// Everything the integrator needs from one scan that does not depend on the voxel grid: points
// deskewed and in the world frame, which rays to cast and which ray segments a range-image
// discontinuity blocks. Built ahead of time on worker threads.
#include <cstdint>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "core/occupancy/voxel_grid.hpp"
#include "core/scan/range_image.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::occupancy {

struct PreparedScan {
  std::size_t index = 0;
  Scan scan;  ///< deskewed, sensor frame at the stamp
  RangeImage image;
  Eigen::Vector3f origin;               ///< sensor position (grid frame)
  std::vector<Eigen::Vector3f> points;  ///< grid frame (world minus the grid offset)
  std::vector<float> range;             ///< sensor-frame range, 0 without return
  std::vector<std::uint8_t> in_range;   ///< 1 when min_range <= range <= max_range
  std::vector<VoxelIndex> voxel;        ///< voxel of each in-range point
  /// One ray per distinct occupied voxel, to its closest point (point index).
  std::vector<std::int32_t> ray_points;
  /// Rays of returns beyond max range, cut at max range: they clear but occupy nothing.
  std::vector<Eigen::Vector3f> clearing_ends;
  /// Discontinuities: the part of a point's ray beyond `from_range` is blocked.
  struct BlockedSegment {
    std::int32_t point;
    float from_range;
  };
  std::vector<BlockedSegment> blocked_segments;

  /// Frees what only the integrator needs (rays, voxels), for scans held back for tracking.
  void trimAfterIntegration();
};

/// Reads and prepares scan `index`. `grid_offset` is subtracted from world coordinates so the
/// grid works with small numbers even for georeferenced poses.
PreparedScan prepareScan(const Sequence& sequence, std::size_t index, const LabelerConfig& config,
                         const Eigen::Vector3d& grid_offset);

}  // namespace dynalabel::occupancy
