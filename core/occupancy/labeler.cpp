#include "core/occupancy/labeler.hpp"

#include <chrono>

#include "core/common/error.hpp"
#include "core/common/ordered_prefetcher.hpp"
#include "core/common/parallel.hpp"
#include "core/occupancy/integrator.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/occupancy/range_choice.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/sequence_with_trajectory.hpp"
#include "core/segmentation/dynamic_clusters.hpp"
#include "core/segmentation/ground_removal.hpp"

namespace dynalabel::occupancy {
namespace {

struct OccupancyInput {
  PreparedScan scan;
  std::vector<segmentation::Surface> surface;
};

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Labeler::Labeler(const Sequence& sequence, LabelerConfig config)
    : sequence_(sequence), config_(config) {
  config_.validate("labeler config");
  if (config_.max_range_m == 0.0) {
    const RangeChoice choice = chooseMaxRange(sequence_);
    config_.max_range_m = std::max(choice.max_range_m, config_.min_range_m + config_.voxel_size_m);
    max_range_reason_ = choice.reason;
  } else {
    max_range_reason_ = "set in the configuration";
  }
}

LabelerStats Labeler::run(const jobs::JobContext& context, const Sink& sink) {
  const std::size_t n = sequence_.size();
  if (!sequence_.info().has_poses || sequence_.trajectory().empty())
    fail(sequence_.info().path + ": the labeler needs sensor poses and this sequence has none");
  LabelerStats stats;
  stats.scans = n;
  stats.max_range_reason = max_range_reason_;
  const auto check_start = std::chrono::steady_clock::now();
  std::unique_ptr<SequenceWithTrajectory> refined;
  if (config_.refine_poses != "never" && n >= 2) {
    registration::RefinementOptions options;
    registration::RefinementReport report;
    std::optional<Trajectory> better;
    if (config_.refine_poses == "always")
      better = registration::refineTrajectory(sequence_, options, report, context);
    else
      better = registration::refineTrajectoryIfInconsistent(sequence_, options, report, context);
    if (better) refined = std::make_unique<SequenceWithTrajectory>(sequence_, std::move(*better));
    stats.pose_median_correction_m = report.median_correction_m;
    stats.poses_refined = report.refined;
    stats.pose_summary = report.summary();
  }
  stats.pose_check_seconds = secondsSince(check_start);
  const Sequence& sequence = refined ? static_cast<const Sequence&>(*refined) : sequence_;
  const Eigen::Vector3d offset = sequence.trajectory().at(sequence.stamp(0))->translation();
  VoxelGrid grid(config_.voxel_size_m);
  Integrator integrator(grid, config_);
  // Workers prepare scans (read, deskew, rays, ground) while this thread integrates in order.
  const int workers = resolveThreads(config_.threads) - 1;
  const std::size_t lookahead = 2 + 2 * static_cast<std::size_t>(std::max(workers, 0));

  const auto start = std::chrono::steady_clock::now();
  if (config_.two_passes) {
    OrderedPrefetcher<PreparedScan> prepared(n, workers, lookahead, [&](std::size_t i) {
      return prepareScan(sequence, i, config_, offset);
    });
    for (std::size_t i = 0; i < n; ++i) {
      context.throwIfCancelled();
      const PreparedScan p = prepared.take(i);
      integrator.integrate(p, Pass::FreeSpace, static_cast<std::int32_t>(i),
                           static_cast<std::int32_t>(i));
      context.report("free space pass", i + 1, n);
    }
  }
  stats.free_space_seconds = secondsSince(start);

  const auto occupancy_start = std::chrono::steady_clock::now();
  OrderedPrefetcher<OccupancyInput> prepared(n, workers, lookahead, [&](std::size_t i) {
    OccupancyInput in{prepareScan(sequence, i, config_, offset), {}};
    const segmentation::GroundParams gp(config_, i);
    in.surface = segmentation::detectGroundAndCeiling(in.scan.points, in.scan.in_range,
                                                      in.scan.image, in.scan.origin, gp);
    return in;
  });
  const auto stamp_base = static_cast<std::int32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    context.throwIfCancelled();
    OccupancyInput in = prepared.take(i);
    const PreparedScan& p = in.scan;
    const auto scan = static_cast<std::int32_t>(i);
    integrator.integrate(p, Pass::Occupancy, stamp_base + scan, scan);
    const auto candidates = integrator.candidatePoints(p, scan);
    const auto seg = segmentation::segmentDynamicObjects(p, candidates, in.surface, config_);
    std::vector<std::uint8_t> dynamic(p.points.size(), 0);
    LabeledScan out;
    out.index = i;
    out.objects = seg.objects;
    out.labels.assign(p.points.size(), label::make(label::kUnlabeled));
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      if (!p.in_range[k]) continue;  // never looked at: unlabeled, not static
      if (seg.object[k] >= 0) {
        dynamic[k] = 1;
        out.labels[k] = label::make(
            label::kMoving, static_cast<std::uint16_t>(std::min(seg.object[k] + 1, 0xFFFF)));
        ++stats.dynamic_points;
      } else {
        out.labels[k] = label::make(label::kStatic);
      }
    }
    stats.dynamic_objects += seg.objects;
    integrator.markDynamic(p, dynamic, scan);
    out.flags = seg.flags;
    sink(std::move(out));
    context.report("point occupancy pass", i + 1, n);
  }
  stats.occupancy_seconds = secondsSince(occupancy_start);
  stats.seconds_per_scan = (stats.free_space_seconds + stats.occupancy_seconds) /
                           static_cast<double>(std::max<std::size_t>(n, 1));
  stats.voxel_blocks = grid.blockCount();
  stats.grid_bytes = grid.memoryBytes();
  stats.free_voxels = grid.countVoxels(VoxelState::Free);
  stats.occupied_voxels = grid.countVoxels(VoxelState::Occupied);
  return stats;
}

}  // namespace dynalabel::occupancy
