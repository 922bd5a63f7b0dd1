#include "core/occupancy/integrator.hpp"

#include "core/occupancy/ray_caster.hpp"

namespace dynalabel::occupancy {

void Integrator::integrate(const PreparedScan& p, Pass pass, std::int32_t stamp,
                           std::int32_t scan) {
  const float voxel = static_cast<float>(grid_.voxelSize());
  const int free_weight = config_.free_space_hits_per_free;
  const bool votes = pass == Pass::FreeSpace && free_weight > 0;
  // 1. Voxels observed now; their neighbours are blocked against noise in points and poses.
  for (std::int32_t i : p.ray_points) {
    Voxel& x = grid_.at(p.voxel[static_cast<std::size_t>(i)]);
    // A scan without points in it ends a held candidate (stamps of one pass are consecutive).
    if (x.mark_scan != stamp && !x.has(Voxel::kOccupiedNow, stamp - 1))
      x.forget(Voxel::kHeldCandidate);
    x.mark(Voxel::kOccupiedNow, stamp);
    if (votes) x.vote(-1);
  }
  if (config_.block_neighbours)
    for (std::int32_t i : p.ray_points)
      grid_.markNeighbourhood(p.voxel[static_cast<std::size_t>(i)], Voxel::kBlockedNow, stamp);

  // 2. Partially occluded voxels behind range-image discontinuities.
  for (const auto& seg : p.blocked_segments) {
    const auto k = static_cast<std::size_t>(seg.point);
    const Eigen::Vector3f dir = (p.points[k] - p.origin) / p.range[k];
    const float to = std::min(p.range[k], static_cast<float>(config_.max_range_m));
    castRay(p.origin + dir * seg.from_range, p.origin + dir * to, voxel, true,
            [&](const VoxelIndex& v) {
              grid_.at(v).mark(Voxel::kBlockedNow, stamp);
              return true;
            });
  }

  // 3. Free space along every ray.
  const bool occupancy = pass == Pass::Occupancy;
  auto carve = [&](const VoxelIndex& v) {
    Voxel& x = grid_.at(v);
    if (x.mark_scan == stamp) {
      if (x.marks & Voxel::kOccupiedNow) return false;  // occluded beyond
      if (x.marks & Voxel::kBlockedNow) return true;    // keeps its state
    }
    x.state = VoxelState::Free;
    x.remember(Voxel::kEverFree);
    if (!x.has(Voxel::kFreedNow, stamp)) {
      x.mark(Voxel::kFreedNow, stamp);
      if (x.free_streak < 255) ++x.free_streak;
      if (votes) x.vote(free_weight);
    }
    return true;
  };
  for (std::int32_t i : p.ray_points)
    castRay(p.origin, p.points[static_cast<std::size_t>(i)], voxel, false, carve);
  for (const auto& end : p.clearing_ends) castRay(p.origin, end, voxel, true, carve);

  // 4. Occupancy: free -> occupied makes a candidate voxel, unless the free-space pass found
  // it holding points far more often than free (a static surface, see heldMostly). It is held
  // while it keeps its points only where it had been seen free for a while: foliage that a ray
  // once passed flickers free and occupied from scan to scan.
  const int held_streak = config_.candidate_window_scans;
  for (std::int32_t i : p.ray_points) {
    Voxel& x = grid_.at(p.voxel[static_cast<std::size_t>(i)]);
    if (occupancy) {
      if (x.state == VoxelState::Free && !x.heldMostly()) {
        x.candidate_scan = scan;
        if (x.free_streak >= held_streak) x.remember(Voxel::kHeldCandidate);
      }
      x.state = VoxelState::Occupied;
    }
    x.free_streak = 0;
  }
}

std::vector<std::uint8_t> Integrator::candidatePoints(const PreparedScan& p,
                                                      std::int32_t scan) const {
  std::vector<std::uint8_t> candidate(p.points.size(), 0);
  const std::int32_t oldest = scan - config_.candidate_window_scans;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    const Voxel* v = grid_.find(p.voxel[i]);
    if (!v) continue;
    const bool recent = v->candidate_scan >= 0 && v->candidate_scan >= oldest;
    // (dynamic_scan is -1 until labelled: no hold at scan 0)
    const bool still_dynamic = scan > 0 && v->dynamic_scan == scan - 1 && v->everFree();
    const bool held = config_.hold_continuously_occupied && v->heldCandidate();
    candidate[i] = (recent || still_dynamic || held) ? 1 : 0;
  }
  return candidate;
}

std::vector<std::uint8_t> Integrator::occupiedBefore(const PreparedScan& p) const {
  std::vector<std::uint8_t> before(p.points.size(), 0);
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    const Voxel* v = grid_.find(p.voxel[i]);
    before[i] = v && v->state == VoxelState::Occupied ? 1 : 0;
  }
  return before;
}

void Integrator::markDynamic(const PreparedScan& p, const std::vector<std::uint8_t>& dynamic,
                             std::int32_t scan) {
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (dynamic[i] && p.in_range[i]) grid_.at(p.voxel[i]).dynamic_scan = scan;
}

}  // namespace dynalabel::occupancy
