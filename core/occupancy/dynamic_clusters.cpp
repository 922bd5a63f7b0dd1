#include "core/occupancy/dynamic_clusters.hpp"

#include <algorithm>
#include <cstdlib>

#include "core/geometry/voxel_key.hpp"
#include "core/segmentation/euclidean_clustering.hpp"
#include "core/segmentation/range_image_clustering.hpp"

namespace dynalabel::occupancy {
using segmentation::Surface;
namespace flag = segmentation::flag;
namespace {

/// Per point of a grown cluster: its voxel is within one voxel of the ground beside it.
/// Blocking (of the neighbours of occupied voxels) keeps such voxels from being seen free
/// whenever the ground next to them is seen, so their points cannot become candidates, moving or
/// not. The ground's height is the lowest ground voxel of the 3 x 3 columns around, of ground
/// points that are not candidates themselves, so a walker's feet taken for ground do not lift it.
/// (A close walker's shoulders are kept off the ground by ground growth staying near its plane.)
std::vector<std::uint8_t> groundBlockedPoints(const PreparedScan& p,
                                              const std::vector<std::uint8_t>& candidates,
                                              const std::vector<Surface>& surface,
                                              const std::vector<std::int32_t>& grown) {
  struct Column {
    std::uint64_t key;
    int ground_z;
  };
  std::vector<Column> columns;
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (p.in_range[i] && surface[i] == Surface::Ground && !candidates[i])
      columns.push_back({voxelKey(p.voxel[i].x(), p.voxel[i].y(), 0), p.voxel[i].z()});
  const auto byKeyThenHeight = [](const Column& a, const Column& b) {
    return a.key != b.key ? a.key < b.key : a.ground_z < b.ground_z;
  };
  std::sort(columns.begin(), columns.end(), byKeyThenHeight);
  // The lowest ground voxel of each column comes first.
  columns.erase(std::unique(columns.begin(), columns.end(),
                            [](const Column& a, const Column& b) { return a.key == b.key; }),
                columns.end());
  std::vector<std::uint8_t> blocked(p.points.size(), 0);
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (grown[i] < 0) continue;
    const VoxelIndex& v = p.voxel[i];
    for (int dx = -1; dx <= 1 && !blocked[i]; ++dx)
      for (int dy = -1; dy <= 1 && !blocked[i]; ++dy) {
        const Column probe{voxelKey(v.x() + dx, v.y() + dy, 0), 0};
        const auto c =
            std::lower_bound(columns.begin(), columns.end(), probe,
                             [](const Column& a, const Column& b) { return a.key < b.key; });
        blocked[i] =
            c != columns.end() && c->key == probe.key && std::abs(v.z() - c->ground_z) <= 1;
      }
  }
  return blocked;
}

}  // namespace

DynamicSegmentation segmentDynamicObjects(const PreparedScan& p,
                                          const std::vector<std::uint8_t>& candidates,
                                          const std::vector<Surface>& surface,
                                          const LabelerConfig& config) {
  const std::size_t n = p.points.size();
  DynamicSegmentation out;
  out.flags.assign(n, 0);
  out.object.assign(n, -1);
  std::vector<std::int32_t> candidate_points;
  std::vector<std::uint8_t>&no_growth = out.no_growth, &usable = out.usable;
  no_growth.assign(n, 0);
  usable.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    usable[i] = p.in_range[i];
    if (config.surface_border_needs_candidate && surface[i] != Surface::None && !candidates[i])
      usable[i] = 0;
    if (surface[i] == Surface::Ground) out.flags[i] |= flag::kGround;
    if (surface[i] == Surface::Ceiling) out.flags[i] |= flag::kCeiling;
    no_growth[i] = surface[i] != Surface::None ? 1 : 0;
    if (candidates[i] && surface[i] == Surface::None) {
      out.flags[i] |= flag::kCandidate;
      candidate_points.push_back(static_cast<std::int32_t>(i));
    }
  }
  // Stage 1: euclidean clusters of candidates; those wider than the minimum diameter seed.
  const auto ids = segmentation::euclideanClusters(
      p.points, candidate_points, static_cast<float>(config.candidate_cluster_radius_m));
  std::int32_t clusters = 0;
  for (auto id : ids) clusters = std::max(clusters, id + 1);
  std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(clusters));
  for (std::size_t k = 0; k < ids.size(); ++k)
    members[static_cast<std::size_t>(ids[k])].push_back(candidate_points[k]);
  std::vector<std::int32_t> seeds;
  for (const auto& m : members) {
    if (segmentation::clusterDiameter(p.points, m) <=
        static_cast<float>(config.min_seed_cluster_diameter_m))
      continue;
    for (auto i : m) {
      out.flags[static_cast<std::size_t>(i)] |= flag::kSeed;
      seeds.push_back(i);
    }
  }
  // Stage 2: their clusters in the full cloud, grown over the range image.
  const auto grown = segmentation::growClustersFromSeeds(
      p.scan.xyz, p.range, p.image, usable, no_growth, seeds,
      static_cast<float>(config.segmentation_angle_deg), p.scan.ring, p.scan.column);
  std::int32_t count = 0;
  for (auto g : grown) count = std::max(count, g + 1);
  // Empty where the rule is off: every point then counts as evidence.
  const std::vector<std::uint8_t> ground_blocked =
      config.validation_skips_ground_blocked ? groundBlockedPoints(p, candidates, surface, grown)
                                             : std::vector<std::uint8_t>{};
  // Per grown cluster: its points and its candidates; those that could have been candidates,
  // and the candidates among them.
  std::vector<std::size_t> size(static_cast<std::size_t>(count), 0),
      all_candidates(static_cast<std::size_t>(count), 0),
      evidence(static_cast<std::size_t>(count), 0),
      candidate_count(static_cast<std::size_t>(count), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (grown[i] < 0) continue;
    const auto g = static_cast<std::size_t>(grown[i]);
    ++size[g];
    const bool candidate = out.flags[i] & flag::kCandidate;
    all_candidates[g] += candidate ? 1 : 0;
    if (!ground_blocked.empty() && ground_blocked[i]) continue;
    ++evidence[g];
    candidate_count[g] += candidate ? 1 : 0;
  }
  // Validation: most points of a moving object are candidates, of those that could be. A cluster
  // with fewer than min_cluster_points of those has no evidence (a patch of ground noise); where
  // they are not its majority (an object barely taller than the ground's neighbours), the paper's
  // ratio over all its points decides.
  const auto min_points = static_cast<std::size_t>(config.min_cluster_points);
  std::vector<std::int32_t> object_of(static_cast<std::size_t>(count), -1);
  for (std::size_t g = 0; g < size.size(); ++g) {
    const bool weigh_evidence = 2 * evidence[g] >= size[g];
    const std::size_t weighed = weigh_evidence ? evidence[g] : size[g];
    const std::size_t moving = weigh_evidence ? candidate_count[g] : all_candidates[g];
    const bool valid =
        size[g] >= min_points && evidence[g] >= min_points &&
        static_cast<double>(moving) >= config.min_candidate_ratio * static_cast<double>(weighed);
    if (valid)
      object_of[g] = static_cast<std::int32_t>(out.objects++);
    else
      ++out.rejected_clusters;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (grown[i] < 0) continue;
    const std::int32_t o = object_of[static_cast<std::size_t>(grown[i])];
    if (o >= 0) {
      out.object[i] = o;
      out.flags[i] |= flag::kDynamic;
    } else {
      out.flags[i] |= flag::kRejected;
    }
  }
  return out;
}

std::vector<std::vector<std::int32_t>> DynamicSegmentation::objectPoints() const {
  std::vector<std::vector<std::int32_t>> points(objects);
  for (std::size_t i = 0; i < object.size(); ++i)
    if (object[i] >= 0)
      points[static_cast<std::size_t>(object[i])].push_back(static_cast<std::int32_t>(i));
  return points;
}

}  // namespace dynalabel::occupancy
