#include "core/odometry/loam.hpp"

#include "core/odometry/feature_cloud_ops.hpp"

namespace dynalabel::odometry {
namespace {

std::vector<Eigen::Vector3f> thinned(const std::vector<Eigen::Vector3f>& points, float voxel) {
  std::vector<Eigen::Vector3f> out;
  for (const auto i : voxelFilterIndices(points, voxel)) out.push_back(points[i]);
  return out;
}

std::vector<Eigen::Vector3f> transformed(const std::vector<Eigen::Vector3f>& points,
                                         const Pose& pose) {
  const Eigen::Isometry3f T = pose.cast<float>();
  std::vector<Eigen::Vector3f> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
  return out;
}

}  // namespace

Loam::Loam(const LoamConfig& config, const Pose& origin)
    : config_(config),
      map_(config.scan_to_map.edge_voxel_m, config.scan_to_map.plane_voxel_m),
      correction_(origin) {}

LoamStep Loam::process(const Scan& scan, const std::vector<std::uint8_t>* dynamic) {
  return process(scan, extractFeatures(scan, config_.features, dynamic));
}

LoamStep Loam::process(const Scan& scan, ScanFeatures features) {
  LoamStep step;
  step.sharp = features.sharp.size();
  step.flat = features.flat.size();
  step.less_sharp = features.less_sharp.size();
  step.less_flat = features.less_flat.size();
  step.discarded_edges = features.discarded_edges;
  step.discarded_planes = features.discarded_planes;

  Pose motion = Pose::Identity();
  double period = previous_period_s_;
  if (scans_ > 0) {
    period = static_cast<double>(scan.stamp_ns - previous_stamp_) * 1e-9;
    if (period <= 0.0) period = previous_period_s_;
    // Constant velocity: the last motion, scaled to this scan's interval.
    const Pose predicted = interpolate(Pose::Identity(), last_motion_, period / previous_period_s_);
    const ScanToScanResult r =
        matchScanToScan(features, previous_, predicted, period, config_.scan_to_scan);
    motion = r.motion;
    step.edge_matches = r.edge_matches;
    step.plane_matches = r.plane_matches;
    step.degenerate = r.degenerate;
    odometry_ = odometry_ * motion;
  }
  // The sweep's own motion is the one just estimated (the first sweep has none yet).
  const auto edges = undistort(features.less_sharp, motion, period);
  const auto planes = undistort(features.less_flat, motion, period);
  previous_ = ScanToScanTarget(edges, features.less_sharp.ring, planes, features.less_flat.ring);

  step.pose = correction_ * odometry_;
  if (scans_ % static_cast<std::size_t>(std::max(1, config_.mapping_period)) == 0)
    mapScan(edges, planes, step);

  if (!features.discarded.points.empty() && discarded_.size() < config_.max_discarded_points) {
    for (const auto& p : transformed(undistort(features.discarded, motion, period), step.pose))
      discarded_.push_back(p);
  }
  previous_stamp_ = scan.stamp_ns;
  previous_period_s_ = period;
  last_motion_ = motion;
  ++scans_;
  return step;
}

void Loam::mapScan(const std::vector<Eigen::Vector3f>& edges,
                   const std::vector<Eigen::Vector3f>& planes, LoamStep& step) {
  const auto& cfg = config_.scan_to_map;
  const auto map_edges = thinned(edges, cfg.edge_voxel_m);
  const auto map_planes = thinned(planes, cfg.plane_voxel_m);
  if (map_.edgeCount() + map_.planeCount() > 0) {
    map_.prepareLocal(step.pose.translation().cast<float>(), cfg.local_radius_m);
    const ScanToMapResult r = matchScanToMap(map_edges, map_planes, map_, step.pose, cfg);
    step.correction_m = (r.pose.translation() - step.pose.translation()).norm();
    step.pose = r.pose;
    correction_ = r.pose * odometry_.inverse();
  }
  step.mapped = true;
  map_.addEdges(transformed(map_edges, step.pose));
  map_.addPlanes(transformed(map_planes, step.pose));
}

}  // namespace dynalabel::odometry
