#pragma once
// LOAM's mapping step (1 Hz): the current scan's edge and planar points, undistorted and placed
// by the odometry, matched against the local feature map: an edge to the line that its five
// nearest map edges form, a planar point to the plane of its five nearest map points.
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.hpp"
#include "core/odometry/feature_map.hpp"

namespace dynalabel::odometry {

struct ScanToMapConfig {
  int iterations = 12;
  int neighbours = 5;
  float max_neighbour_distance_m = 1.0f;  ///< all five within this of the query
  double line_eigen_ratio = 3.0;          ///< largest / middle eigenvalue for a line
  double plane_tolerance_m = 0.2;         ///< every neighbour this close to the fitted plane
  double huber_m = 0.1;
  double converged_update = 1e-5;
  float edge_voxel_m = 0.2f;  ///< map and query resolution
  float plane_voxel_m = 0.4f;
  float local_radius_m = 80.0f;  ///< map part searched around the sensor
};

struct ScanToMapResult {
  Pose pose = Pose::Identity();  ///< world <- sensor at the scan stamp
  std::size_t edge_matches = 0;
  std::size_t plane_matches = 0;
  double rms_m = 0.0;
  int iterations = 0;
  bool degenerate = false;
};

/// `edges`/`planes`: undistorted feature points in the sensor frame. The map must have had
/// prepareLocal() called around the guess.
ScanToMapResult matchScanToMap(const std::vector<Eigen::Vector3f>& edges,
                               const std::vector<Eigen::Vector3f>& planes, const FeatureMap& map,
                               const Pose& guess, const ScanToMapConfig& config);

}  // namespace dynalabel::odometry
