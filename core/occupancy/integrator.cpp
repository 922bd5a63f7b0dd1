#include "core/occupancy/integrator.hpp"

#include "core/occupancy/ray_caster.hpp"

namespace dynalabel::occupancy {

void Integrator::integrate(const PreparedScan& p, Pass pass, std::int32_t stamp,
                           std::int32_t scan) {
  const float voxel = static_cast<float>(grid_.voxelSize());
  // 1. Voxels observed now; their neighbours are blocked against noise in points and poses.
  for (std::int32_t i : p.ray_points) {
    const VoxelIndex& v = p.voxel[static_cast<std::size_t>(i)];
    grid_.at(v).mark(Voxel::kOccupiedNow, stamp);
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
    x.ever_free = true;
    return true;
  };
  for (std::int32_t i : p.ray_points)
    castRay(p.origin, p.points[static_cast<std::size_t>(i)], voxel, false, carve);
  for (const auto& end : p.clearing_ends) castRay(p.origin, end, voxel, true, carve);

  // 4. Occupancy: free -> occupied makes a candidate voxel.
  if (!occupancy) return;
  for (std::int32_t i : p.ray_points) {
    Voxel& x = grid_.at(p.voxel[static_cast<std::size_t>(i)]);
    if (x.state == VoxelState::Free) x.candidate_scan = scan;
    x.state = VoxelState::Occupied;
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
    const bool still_dynamic = v->dynamic_scan == scan - 1 && v->ever_free;
    candidate[i] = (recent || still_dynamic) ? 1 : 0;
  }
  return candidate;
}

void Integrator::markDynamic(const PreparedScan& p, const std::vector<std::uint8_t>& dynamic,
                             std::int32_t scan) {
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (dynamic[i] && p.in_range[i]) grid_.at(p.voxel[i]).dynamic_scan = scan;
}

}  // namespace dynalabel::occupancy
