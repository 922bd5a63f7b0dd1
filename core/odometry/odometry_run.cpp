#include "core/odometry/odometry_run.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/ordered_prefetcher.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel::odometry {
namespace {

struct PreparedScan {
  Scan scan;
  ScanFeatures features;
  bool had_labels = false;
  double seconds = 0.0;  ///< feature extraction time
};

std::vector<std::uint8_t> dynamicFlags(const Labels& labels, const Scan& scan, std::size_t i) {
  if (labels.size() != scan.size())
    fail("labels of scan " + std::to_string(i) + " have " + std::to_string(labels.size()) +
         " entries for " + std::to_string(scan.size()) + " points");
  std::vector<std::uint8_t> flags(labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k) flags[k] = label::isMoving(labels[k]) ? 1 : 0;
  return flags;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// One pass of LOAM over the sequence. With `motion` (the previous pass's trajectory) each
/// scan is undistorted by it first, and LOAM's own constant-velocity undistortion is switched
/// off by zeroing the point times.
OdometryRun runPass(const Sequence& sequence, const LabelLookup& labels,
                    const OdometryOptions& options, const jobs::JobContext& context,
                    const Pose& origin, const Trajectory* motion, const std::string& stage) {
  OdometryRun run;
  run.dynamic_aware = static_cast<bool>(labels);
  const std::size_t n = sequence.size();
  const FeatureConfig& feature_config = options.loam.features;
  OrderedPrefetcher<PreparedScan> prepared(n, std::max(0, options.threads), 4, [&](std::size_t i) {
    PreparedScan p;
    p.scan = sequence.readScan(i);
    if (motion) {
      deskew(p.scan, *motion);
      std::fill(p.scan.time.begin(), p.scan.time.end(), 0.0f);
    }
    std::optional<std::vector<std::uint8_t>> flags;
    if (labels) {
      if (const auto l = labels(i)) {
        flags = dynamicFlags(*l, p.scan, i);
        p.had_labels = true;
      }
    }
    const auto t = std::chrono::steady_clock::now();
    p.features = extractFeatures(p.scan, feature_config, flags ? &*flags : nullptr);
    p.seconds = since(t);
    return p;
  });

  Loam loam(options.loam, origin);
  std::vector<StampedPose> poses;
  for (std::size_t i = 0; i < n; ++i) {
    context.throwIfCancelled();
    PreparedScan p = prepared.take(i);
    if (run.dynamic_aware && !p.had_labels) ++run.scans_without_labels;
    const auto t = std::chrono::steady_clock::now();
    const LoamStep step = loam.process(p.scan, std::move(p.features));
    run.odometry_seconds += p.seconds + since(t);
    if (!poses.empty() && p.scan.stamp_ns <= poses.back().stamp_ns)
      fail("scan " + std::to_string(i) + " is not later than the scan before it");
    poses.push_back({p.scan.stamp_ns, step.pose});
    run.steps.push_back(step);
    context.report(stage, i + 1, n);
  }
  run.trajectory = Trajectory(std::move(poses));
  if (options.keep_map) {
    run.map_points = loam.map().planePoints();
    const auto edges = loam.map().edgePoints();
    run.map_points.insert(run.map_points.end(), edges.begin(), edges.end());
    run.discarded_points = loam.discardedPoints();
  }
  return run;
}

}  // namespace

double OdometryRun::odometrySecondsPerScan() const {
  return steps.empty() ? 0.0 : odometry_seconds / static_cast<double>(steps.size());
}

double OdometryRun::meanCorrection() const {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 1; i < steps.size(); ++i)
    if (steps[i].mapped) {
      sum += steps[i].correction_m;
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double OdometryRun::maxCorrection() const {
  double m = 0.0;
  for (const auto& s : steps)
    if (s.mapped) m = std::max(m, s.correction_m);
  return m;
}

OdometryRun runOdometry(const Sequence& sequence, const LabelLookup& labels,
                        const OdometryOptions& options, const jobs::JobContext& context) {
  const auto start = std::chrono::steady_clock::now();
  if (sequence.size() == 0) fail("the sequence has no scans");
  if (options.deskew_passes < 1 || options.deskew_passes > 10)
    fail("deskew passes must be between 1 and 10, not " + std::to_string(options.deskew_passes));
  Pose origin = Pose::Identity();
  if (options.start_at_first_pose && !sequence.trajectory().empty())
    origin = sequence.trajectory().at(sequence.stamp(0)).value_or(Pose::Identity());
  OdometryRun run;
  double odometry_seconds = 0.0;
  for (int pass = 1; pass <= options.deskew_passes; ++pass) {
    const std::string stage =
        options.deskew_passes == 1
            ? std::string("odometry")
            : "odometry pass " + std::to_string(pass) + "/" + std::to_string(options.deskew_passes);
    // The previous pass's poses are at the scan stamps; the sweeps reach beyond the last one.
    const Trajectory covered = pass == 1 ? Trajectory() : coverSweeps(run.trajectory, sequence);
    const Trajectory* motion = pass == 1 ? nullptr : &covered;
    OdometryRun next = runPass(sequence, labels, options, context, origin, motion, stage);
    odometry_seconds += next.odometry_seconds;
    run = std::move(next);
  }
  run.odometry_seconds = odometry_seconds;
  run.deskew_passes = options.deskew_passes;
  run.seconds = since(start);
  return run;
}

nlohmann::json toJson(const OdometryRun& run) {
  nlohmann::json j;
  const double n = std::max<double>(1.0, static_cast<double>(run.steps.size()));
  double sharp = 0, flat = 0, less_flat = 0, discarded = 0, kept = 0;
  std::size_t degenerate = 0;
  for (const auto& s : run.steps) {
    sharp += static_cast<double>(s.sharp);
    flat += static_cast<double>(s.flat);
    less_flat += static_cast<double>(s.less_flat);
    discarded += static_cast<double>(s.discarded_edges + s.discarded_planes);
    kept += static_cast<double>(s.less_sharp + s.less_flat);
    degenerate += s.degenerate ? 1 : 0;
  }
  j["scans"] = run.steps.size();
  j["dynamic_aware"] = run.dynamic_aware;
  j["deskew_passes"] = run.deskew_passes;
  j["scans_without_labels"] = run.scans_without_labels;
  j["seconds"] = run.seconds;
  j["seconds_per_scan"] = run.seconds / n;
  j["odometry_seconds_per_scan"] = run.odometrySecondsPerScan();
  j["mean_sharp_per_scan"] = sharp / n;
  j["mean_flat_per_scan"] = flat / n;
  j["mean_less_flat_per_scan"] = less_flat / n;
  j["discarded_feature_fraction"] = discarded + kept > 0 ? discarded / (discarded + kept) : 0.0;
  j["degenerate_scans"] = degenerate;
  j["mean_correction_m"] = run.meanCorrection();
  j["max_correction_m"] = run.maxCorrection();
  return j;
}

}  // namespace dynalabel::odometry
