#include "core/occupancy/labeler.hpp"

#include <chrono>
#include <deque>
#include <optional>

#include "core/common/error.hpp"
#include "core/common/ordered_prefetcher.hpp"
#include "core/common/parallel.hpp"
#include "core/occupancy/dynamic_clusters.hpp"
#include "core/occupancy/integrator.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/occupancy/range_choice.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/sequence_with_trajectory.hpp"
#include "core/segmentation/ground_removal.hpp"
#include "core/tracking/tracker.hpp"

namespace dynalabel::occupancy {
namespace {

struct OccupancyInput {
  PreparedScan scan;
  std::vector<segmentation::Surface> surface;
};

/// A scan integrated in the occupancy pass, waiting for its tracks to settle.
struct HeldScan {
  PreparedScan scan;
  DynamicSegmentation seg;
  std::vector<std::uint8_t> occupied_before;
};

tracking::TrackerConfig trackerConfig(const LabelerConfig& c, const SensorModel& sensor) {
  tracking::TrackerConfig t;
  t.voxel_size_m = static_cast<float>(c.voxel_size_m);
  t.window_scans = c.track_window_scans;
  t.motion_window_scans = c.track_motion_window_scans;
  t.min_displacement_m = static_cast<float>(c.track_min_displacement_m);
  t.min_validated_scans = c.track_min_validated_scans;
  t.rest_overrides_validation = c.track_rest_is_static;
  t.segmentation_angle_deg = static_cast<float>(c.segmentation_angle_deg);
  t.min_points = c.min_cluster_points;
  const auto [lowest, highest] =
      std::minmax_element(sensor.elevation_rad.begin(), sensor.elevation_rad.end());
  if (sensor.rings > 1 && lowest != sensor.elevation_rad.end())
    t.beam_spacing_rad = static_cast<float>((*highest - *lowest) / (sensor.rings - 1));
  return t;
}

tracking::ScanView trackingView(const HeldScan& h, std::int64_t first_stamp) {
  tracking::ScanView v;
  v.scan = h.scan.index;
  v.time_s = static_cast<double>(h.scan.scan.stamp_ns - first_stamp) * 1e-9;
  v.world = &h.scan.points;
  v.sensor = &h.scan.scan.xyz;
  v.range = &h.scan.range;
  v.ring = &h.scan.scan.ring;
  v.column = &h.scan.scan.column;
  v.image = &h.scan.image;
  v.usable = &h.seg.usable;
  v.no_growth = &h.seg.no_growth;
  v.occupied_before = &h.occupied_before;
  v.validated = h.seg.objectPoints();
  return v;
}

/// Labels: moving where a cluster was validated (unless its track is at rest there) or a moving
/// track passes, static elsewhere in range, unlabeled (0) outside it. Moving points carry their
/// track (or, without tracks, their object in this scan) as instance.
LabeledScan labelScan(HeldScan& h, const tracking::TrackedScan* tracked, LabelerStats& stats) {
  const PreparedScan& p = h.scan;
  const auto& seg = h.seg;
  LabeledScan out;
  out.index = p.index;
  out.objects = seg.objects;
  out.flags = std::move(h.seg.flags);
  if (tracked) out.track = tracked->track;
  out.labels.assign(p.points.size(), label::make(label::kUnlabeled));
  for (std::size_t k = 0; k < p.points.size(); ++k) {
    if (!p.in_range[k]) continue;  // never looked at: unlabeled, not static
    const bool at_rest = tracked && tracked->at_rest[k];
    const bool validated = seg.object[k] >= 0 && !at_rest;
    const bool by_track = tracked && !validated && tracked->moving[k];
    if (!validated && !by_track) {
      out.labels[k] = label::make(label::kStatic);
      if (at_rest) {
        out.flags[k] |= segmentation::flag::kAtRest;
        ++stats.at_rest_points;
      }
      continue;
    }
    const std::int32_t instance =
        tracked && tracked->track[k] >= 0 ? tracked->track[k] : seg.object[k];
    out.labels[k] =
        label::make(label::kMoving, static_cast<std::uint16_t>(std::min(instance + 1, 0xFFFF)));
    ++stats.dynamic_points;
    if (by_track) {
      out.flags[k] |= segmentation::flag::kTracked;
      ++stats.tracked_points;
    }
  }
  stats.dynamic_objects += seg.objects;
  return out;
}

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
    registration::RefinementReport report;
    std::optional<Trajectory> better =
        registration::refineTrajectoryInMode(sequence_, config_.refine_poses, report, context);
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
    const segmentation::GroundParams gp = config_.groundParams(i);
    in.surface = segmentation::detectGroundAndCeiling(in.scan.points, in.scan.in_range,
                                                      in.scan.image, in.scan.origin, gp);
    return in;
  });
  // Scans wait here until their tracks are settled (tracks reach back `track_window_scans`).
  std::deque<HeldScan> held;
  std::optional<tracking::Tracker> tracker;
  if (config_.tracks) tracker.emplace(trackerConfig(config_, sequence.sensor()));
  const std::int64_t first_stamp = sequence.stamp(0);
  // Progress counts the scans handed on: with tracks they trail the integration a little.
  std::size_t emitted = 0;
  auto emit = [&](HeldScan& h, const tracking::TrackedScan* tracked) {
    sink(labelScan(h, tracked, stats));
    context.report("point occupancy pass", ++emitted, n);
  };
  auto emitFinal = [&] {
    while (auto tracked = tracker->takeFinal()) {
      context.throwIfCancelled();
      emit(held.front(), &*tracked);
      held.pop_front();
    }
  };
  const auto stamp_base = static_cast<std::int32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    context.throwIfCancelled();
    OccupancyInput in = prepared.take(i);
    const PreparedScan& p = in.scan;
    const auto scan = static_cast<std::int32_t>(i);
    std::vector<std::uint8_t> occupied_before;
    if (tracker) occupied_before = integrator.occupiedBefore(p);
    integrator.integrate(p, Pass::Occupancy, stamp_base + scan, scan);
    const auto candidates = integrator.candidatePoints(p, scan);
    auto seg = segmentDynamicObjects(p, candidates, in.surface, config_);
    std::vector<std::uint8_t> dynamic(p.points.size(), 0);
    for (std::size_t k = 0; k < p.points.size(); ++k) dynamic[k] = seg.object[k] >= 0;
    integrator.markDynamic(p, dynamic, scan);
    held.push_back(HeldScan{std::move(in.scan), std::move(seg), std::move(occupied_before)});
    if (!tracker) {
      emit(held.back(), nullptr);
      held.pop_back();
      continue;
    }
    held.back().scan.trimAfterIntegration();
    tracker->add(trackingView(held.back(), first_stamp));
    emitFinal();
  }
  if (tracker) {
    tracker->finish();
    emitFinal();
    stats.tracks = tracker->tracks();
    stats.grid_offset = offset;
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
