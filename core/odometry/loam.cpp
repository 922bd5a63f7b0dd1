#include "core/odometry/loam.hpp"

#include "core/geometry/voxel_filter.hpp"
#include "core/odometry/feature_cloud_ops.hpp"

namespace dynalabel::odometry {
namespace {

constexpr int kFirstStepRounds = 4;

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
    // Constant velocity: the last motion, scaled to this scan's interval. The first step has
    // none to go by and may be a metre or more (a car at 13 m/s): it is searched coarse to fine.
    const ScanToScanResult r =
        scans_ == 1 ? matchFirstStep(features, period)
                    : matchScanToScan(
                          features, previous_,
                          interpolate(Pose::Identity(), last_motion_, period / previous_period_s_),
                          period, config_.scan_to_scan);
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
  if (scans_ == 0) {
    first_edges_ = features.less_sharp;
    first_planes_ = features.less_flat;
  } else if (scans_ == 1) {
    first_edges_ = FeatureCloud();
    first_planes_ = FeatureCloud();
  }
  previous_stamp_ = scan.stamp_ns;
  previous_period_s_ = period;
  last_motion_ = motion;
  ++scans_;
  return step;
}

ScanToScanResult Loam::matchFirstStep(const ScanFeatures& features, double period) {
  // Wide correspondences first find the step, narrow ones then fix it.
  ScanToScanConfig stage = config_.scan_to_scan;
  Pose motion = Pose::Identity();
  for (const float scale : {4.0f, 2.0f}) {
    stage.max_correspondence_m = scale * config_.scan_to_scan.max_correspondence_m;
    stage.huber_m = scale * config_.scan_to_scan.huber_m;
    motion = matchScanToScan(features, previous_, motion, period, stage).motion;
  }
  // The first sweep could not be undistorted when it came: now its motion is known (the same
  // velocity). It is undistorted again and matched again, a few times: the target's own
  // distortion pulls the estimate towards the motion it was undistorted with.
  stage.max_correspondence_m = config_.scan_to_scan.max_correspondence_m;
  stage.huber_m = config_.scan_to_scan.huber_m;
  ScanToScanResult result;
  std::vector<Eigen::Vector3f> edges, planes;
  for (int round = 0; round < kFirstStepRounds; ++round) {
    edges = undistort(first_edges_, motion, period);
    planes = undistort(first_planes_, motion, period);
    previous_ = ScanToScanTarget(edges, first_edges_.ring, planes, first_planes_.ring);
    result = matchScanToScan(features, previous_, motion, period, stage);
    motion = result.motion;
  }
  map_ = FeatureMap(config_.scan_to_map.edge_voxel_m, config_.scan_to_map.plane_voxel_m);
  addToMap(edges, planes, correction_);
  return result;
}

void Loam::addToMap(const std::vector<Eigen::Vector3f>& edges,
                    const std::vector<Eigen::Vector3f>& planes, const Pose& pose) {
  const auto& cfg = config_.scan_to_map;
  map_.addEdges(transformed(voxelDownsample(edges, cfg.edge_voxel_m), pose));
  map_.addPlanes(transformed(voxelDownsample(planes, cfg.plane_voxel_m), pose));
}

void Loam::mapScan(const std::vector<Eigen::Vector3f>& edges,
                   const std::vector<Eigen::Vector3f>& planes, LoamStep& step) {
  const auto& cfg = config_.scan_to_map;
  const auto map_edges = voxelDownsample(edges, cfg.edge_voxel_m);
  const auto map_planes = voxelDownsample(planes, cfg.plane_voxel_m);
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
