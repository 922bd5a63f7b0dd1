#include "core/occupancy/prepared_scan.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/geometry/voxel_key.hpp"
#include "core/scan/scan_in_world.hpp"

namespace dynalabel::occupancy {
namespace {

/// Keeps, per voxel key, the point with the smallest range (open addressing, reused per call).
std::vector<std::int32_t> closestPerVoxel(const std::vector<VoxelIndex>& voxel,
                                          const std::vector<float>& range,
                                          const std::vector<std::uint8_t>& use) {
  std::size_t capacity = 1;
  while (capacity < 2 * voxel.size() + 16) capacity <<= 1;
  std::vector<std::int32_t> slot(capacity, -1);
  auto hash = [](const VoxelIndex& v) { return static_cast<std::size_t>(mixKey(voxelKey(v))); };
  const std::size_t mask = capacity - 1;
  for (std::size_t i = 0; i < voxel.size(); ++i) {
    if (!use[i]) continue;
    for (std::size_t s = hash(voxel[i]) & mask;; s = (s + 1) & mask) {
      const std::int32_t j = slot[s];
      if (j < 0) {
        slot[s] = static_cast<std::int32_t>(i);
        break;
      }
      if (voxel[static_cast<std::size_t>(j)] == voxel[i]) {
        if (range[i] < range[static_cast<std::size_t>(j)]) slot[s] = static_cast<std::int32_t>(i);
        break;
      }
    }
  }
  std::vector<std::int32_t> rays;
  for (std::int32_t j : slot)
    if (j >= 0) rays.push_back(j);
  std::sort(rays.begin(), rays.end());  // deterministic order
  return rays;
}

}  // namespace

PreparedScan prepareScan(const Sequence& sequence, std::size_t index, const LabelerConfig& config,
                         const Eigen::Vector3d& grid_offset) {
  if (config.max_range_m <= config.min_range_m)
    fail("the labeller's maximum range is not set (0 means: choose it, see chooseMaxRange)");
  PreparedScan p;
  p.index = index;
  ScanInWorld in_world = readScanInWorld(sequence, index, grid_offset, config.deskew);
  p.scan = std::move(in_world.scan);
  p.image = std::move(in_world.image);
  p.origin = in_world.origin;
  p.points = std::move(in_world.points);
  const Scan& scan = p.scan;
  const std::size_t n = scan.size();
  p.range.resize(n);
  p.in_range.assign(n, 0);
  p.voxel.assign(n, VoxelIndex::Zero());
  const float min_r = static_cast<float>(config.min_range_m),
              max_r = static_cast<float>(config.max_range_m);
  const float inv_voxel = static_cast<float>(1.0 / config.voxel_size_m);
  std::vector<std::uint8_t> beyond(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float r = scan.hasReturn(i) ? scan.range(i) : 0.0f;
    p.range[i] = r;
    if (r >= min_r && r <= max_r) {
      p.in_range[i] = 1;
      p.voxel[i] = voxelOf(p.points[i], inv_voxel);
    } else if (r > max_r) {
      beyond[i] = 1;
    }
  }
  p.ray_points = closestPerVoxel(p.voxel, p.range, p.in_range);

  // Clearing rays for far returns, one per voxel at the cut. Like an integrated ray, which
  // leaves its end voxel and that voxel's neighbours alone, a clearing ray stops two voxels short
  // of its return: a surface just beyond the cut must not be carved out by its own beams.
  std::vector<VoxelIndex> cut_voxel(n, VoxelIndex::Zero());
  std::vector<float> cut_range(n, 0.0f);
  const float clear_margin = 2.0f * static_cast<float>(config.voxel_size_m);
  auto clearingEnd = [&](std::size_t i) {
    const float to = std::min(max_r, p.range[i] - clear_margin);
    return Eigen::Vector3f(p.origin + (p.points[i] - p.origin) * (to / p.range[i]));
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!beyond[i]) continue;
    cut_voxel[i] = voxelOf(clearingEnd(i), inv_voxel);
  }
  for (std::int32_t i : closestPerVoxel(cut_voxel, cut_range, beyond))
    p.clearing_ends.push_back(clearingEnd(static_cast<std::size_t>(i)));

  if (config.block_discontinuities) {
    // p2's ray is blocked beyond r1 when a range-image neighbour p1 is nearer by > voxel size.
    const float jump = static_cast<float>(config.voxel_size_m);
    const RangeImage& im = p.image;
    for (int r = 0; r < im.rows(); ++r) {
      for (int c = 0; c < im.cols(); ++c) {
        const std::int32_t i2 = im.index(r, c);
        if (i2 == RangeImage::kEmpty) continue;
        const float r2 = im.range(r, c);
        float r1 = r2;
        const int neighbours[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
        for (const auto& nb : neighbours) {
          if (nb[0] < 0 || nb[0] >= im.rows()) continue;
          const int cc = im.wrapColumn(nb[1]);
          if (im.empty(nb[0], cc)) continue;
          const float rn = im.range(nb[0], cc);
          if (rn >= min_r && r2 - rn > jump) r1 = std::min(r1, rn);
        }
        if (r1 < r2 && r1 < max_r) p.blocked_segments.push_back({i2, r1});
      }
    }
  }
  return p;
}

void PreparedScan::trimAfterIntegration() {
  std::vector<std::int32_t>().swap(ray_points);
  std::vector<VoxelIndex>().swap(voxel);
  std::vector<Eigen::Vector3f>().swap(clearing_ends);
  std::vector<BlockedSegment>().swap(blocked_segments);
  std::vector<float>().swap(scan.intensity);
  std::vector<float>().swap(scan.time);
}

}  // namespace dynalabel::occupancy
