#include "core/occupancy/dynamic_clusters.hpp"

#include "core/segmentation/euclidean_clustering.hpp"
#include "core/segmentation/range_image_clustering.hpp"

namespace dynalabel::occupancy {
using segmentation::Surface;
namespace flag = segmentation::flag;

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
  std::vector<std::size_t> size(static_cast<std::size_t>(count), 0),
      candidate_count(static_cast<std::size_t>(count), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (grown[i] < 0) continue;
    ++size[static_cast<std::size_t>(grown[i])];
    candidate_count[static_cast<std::size_t>(grown[i])] +=
        (out.flags[i] & flag::kCandidate) ? 1 : 0;
  }
  // Validation: most points of a moving object are candidates.
  std::vector<std::int32_t> object_of(static_cast<std::size_t>(count), -1);
  for (std::size_t g = 0; g < size.size(); ++g) {
    const bool valid = size[g] >= static_cast<std::size_t>(config.min_cluster_points) &&
                       static_cast<double>(candidate_count[g]) >=
                           config.min_candidate_ratio * static_cast<double>(size[g]);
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
