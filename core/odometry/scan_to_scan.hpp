#pragma once
// LOAM's odometry step (10 Hz): the current scan's sharp and flat points matched against the
// previous scan's less-sharp and less-flat points, edge to line and plane to plane, while the
// current points are undistorted with the motion being estimated.
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/odometry/loam_features.hpp"
#include "core/registration/point_kd_tree.hpp"

namespace dynalabel::odometry {

struct ScanToScanConfig {
  int iterations = 15;
  float max_correspondence_m = 1.0f;  ///< nearest target point farther than this: no match
  int nearby_rings = 2;               ///< the second line/plane point comes from rings +-2
  int neighbours_searched = 10;
  double huber_m = 0.1;
  double converged_update = 1e-5;  ///< |xi| below which the step stops
};

/// The previous scan's targets, undistorted into its stamp frame.
class ScanToScanTarget {
 public:
  ScanToScanTarget() = default;
  ScanToScanTarget(std::vector<Eigen::Vector3f> edges, std::vector<std::uint16_t> edge_rings,
                   std::vector<Eigen::Vector3f> planes, std::vector<std::uint16_t> plane_rings);
  bool empty() const { return edges_.empty() && planes_.empty(); }
  const registration::PointKdTree& edges() const { return edges_; }
  const registration::PointKdTree& planes() const { return planes_; }
  std::uint16_t edgeRing(std::size_t i) const { return edge_rings_[i]; }
  std::uint16_t planeRing(std::size_t i) const { return plane_rings_[i]; }

 private:
  registration::PointKdTree edges_, planes_;
  std::vector<std::uint16_t> edge_rings_, plane_rings_;
};

struct ScanToScanResult {
  Pose motion = Pose::Identity();  ///< pose of the current stamp's frame in the previous one
  std::size_t edge_matches = 0;
  std::size_t plane_matches = 0;
  double rms_m = 0.0;
  int iterations = 0;
  bool degenerate = false;
};

/// Estimates the motion since the previous scan, starting from `initial` (constant velocity).
/// `period_s`: time between the two stamps, over which `motion` is spread for undistortion.
ScanToScanResult matchScanToScan(const ScanFeatures& current, const ScanToScanTarget& previous,
                                 const Pose& initial, double period_s,
                                 const ScanToScanConfig& config);

}  // namespace dynalabel::odometry
