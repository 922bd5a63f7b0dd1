#include "core/odometry/scan_to_scan.hpp"

#include <cstdlib>

#include "core/odometry/feature_cloud_ops.hpp"
#include "core/odometry/pose_solver.hpp"

namespace dynalabel::odometry {
namespace {

class CorrespondenceFinder {
 public:
  CorrespondenceFinder(const ScanToScanTarget& target, const ScanToScanConfig& config)
      : target_(target), config_(config) {}

  // Edge: the nearest target edge point and the nearest one on a nearby (other) ring.
  bool line(const Eigen::Vector3f& x, LineConstraint& out) {
    const auto& tree = target_.edges();
    if (!search(tree, x)) return false;
    const std::uint32_t j = idx_[0];
    const int ring_j = target_.edgeRing(j);
    for (std::size_t k = 1; k < idx_.size(); ++k) {
      const int ring = target_.edgeRing(idx_[k]);
      if (ring == ring_j || std::abs(ring - ring_j) > config_.nearby_rings || !near(k)) continue;
      const Eigen::Vector3d a = tree.point(j).cast<double>(),
                            b = tree.point(idx_[k]).cast<double>();
      if ((b - a).norm() < 1e-3) continue;
      out.point = a;
      out.direction = (b - a).normalized();
      return true;
    }
    return false;
  }

  // Plane: the nearest target planar point, the nearest on its ring and on a nearby ring.
  bool plane(const Eigen::Vector3f& x, PlaneConstraint& out) {
    const auto& tree = target_.planes();
    if (!search(tree, x)) return false;
    const std::uint32_t j = idx_[0];
    const int ring_j = target_.planeRing(j);
    std::int64_t same = -1, other = -1;
    for (std::size_t k = 1; k < idx_.size() && (same < 0 || other < 0); ++k) {
      if (!near(k)) break;
      const int ring = target_.planeRing(idx_[k]);
      if (ring == ring_j && same < 0)
        same = idx_[k];
      else if (ring != ring_j && std::abs(ring - ring_j) <= config_.nearby_rings && other < 0)
        other = idx_[k];
    }
    if (same < 0 || other < 0) return false;
    const Eigen::Vector3d a = tree.point(j).cast<double>();
    const Eigen::Vector3d b = tree.point(static_cast<std::size_t>(same)).cast<double>();
    const Eigen::Vector3d c = tree.point(static_cast<std::size_t>(other)).cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-6) return false;
    out.normal = n.normalized();
    out.offset = -out.normal.dot(a);
    return true;
  }

 private:
  bool search(const registration::PointKdTree& tree, const Eigen::Vector3f& x) {
    if (tree.empty()) return false;
    tree.knn(x, static_cast<std::size_t>(config_.neighbours_searched), idx_, d2_);
    return !idx_.empty() && near(0);
  }
  bool near(std::size_t k) const {
    return d2_[k] <= config_.max_correspondence_m * config_.max_correspondence_m;
  }

  const ScanToScanTarget& target_;
  const ScanToScanConfig& config_;
  std::vector<std::uint32_t> idx_;
  std::vector<float> d2_;
};

}  // namespace

ScanToScanTarget::ScanToScanTarget(std::vector<Eigen::Vector3f> edges,
                                   std::vector<std::uint16_t> edge_rings,
                                   std::vector<Eigen::Vector3f> planes,
                                   std::vector<std::uint16_t> plane_rings)
    : edges_(std::move(edges)),
      planes_(std::move(planes)),
      edge_rings_(std::move(edge_rings)),
      plane_rings_(std::move(plane_rings)) {}

ScanToScanResult matchScanToScan(const ScanFeatures& current, const ScanToScanTarget& previous,
                                 const Pose& initial, double period_s,
                                 const ScanToScanConfig& config) {
  ScanToScanResult result;
  result.motion = initial;
  if (previous.empty()) return result;
  CorrespondenceFinder finder(previous, config);
  Constraints constraints;
  for (int it = 0; it < config.iterations; ++it) {
    // Undistort with the current estimate, so the sweep's own motion is estimated as well.
    const auto sharp = undistort(current.sharp, result.motion, period_s);
    const auto flat = undistort(current.flat, result.motion, period_s);
    collectConstraints(finder, sharp, flat, result.motion.cast<float>(), constraints);
    const SolverStep step = gaussNewtonStep(constraints, result.motion, config.huber_m);
    result.iterations = it + 1;
    result.edge_matches = constraints.lines.size();
    result.plane_matches = constraints.planes.size();
    result.rms_m = step.rms_m;
    result.degenerate = step.degenerate;
    result.motion = step.pose;
    if (step.update_norm < config.converged_update) break;
  }
  return result;
}

}  // namespace dynalabel::odometry
