#pragma once
// Integrates one prepared scan into the voxel grid (the paper's voxel integration):
// rays from the sensor to the closest point per voxel stop at voxels occupied by the current
// scan, leave blocked voxels unchanged and set every other voxel they cross free. In the
// occupancy pass, voxels holding points turn occupied; those that were free become candidates,
// unless the free-space pass saw them hold points far more often than free (Voxel::heldMostly).
#include <cstdint>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/occupancy/voxel_grid.hpp"

namespace dynalabel::occupancy {

enum class Pass { FreeSpace, Occupancy };

class Integrator {
 public:
  Integrator(VoxelGrid& grid, const LabelerConfig& config) : grid_(grid), config_(config) {}

  /// `stamp` must be unique per integration (marks are per-scan); `scan` is the scan index
  /// recorded for candidates in the occupancy pass.
  void integrate(const PreparedScan& p, Pass pass, std::int32_t stamp, std::int32_t scan);

  /// Candidate points of scan `scan` (after integrating it in the occupancy pass): points in
  /// voxels that turned occupied during the last `candidate_window_scans` scans, and points in
  /// voxels labelled dynamic in the previous scan that have been free at least once (in this
  /// pass or in the free-space pass, which knows all space that was free during the sequence);
  /// with `hold_continuously_occupied`, also points in voxels that turned occupied after a free
  /// streak of the window's length and have held points in every scan since.
  std::vector<std::uint8_t> candidatePoints(const PreparedScan& p, std::int32_t scan) const;

  /// Per point: its voxel holds points from earlier scans (occupied, not carved free since).
  /// Asked before integrating the scan: where a tracked object enters such voxels, it is more
  /// likely a static surface seen anew than an object moving.
  std::vector<std::uint8_t> occupiedBefore(const PreparedScan& p) const;

  /// Records the voxels of the points labelled dynamic in `scan`.
  void markDynamic(const PreparedScan& p, const std::vector<std::uint8_t>& dynamic,
                   std::int32_t scan);

 private:
  VoxelGrid& grid_;
  const LabelerConfig& config_;
};

}  // namespace dynalabel::occupancy
