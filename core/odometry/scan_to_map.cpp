#include "core/odometry/scan_to_map.hpp"

#include <Eigen/Eigenvalues>

#include "core/odometry/pose_solver.hpp"

namespace dynalabel::odometry {
namespace {

struct Neighbourhood {
  Eigen::Vector3d mean;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;  ///< ascending eigenvalues
  std::vector<Eigen::Vector3d> points;
};

class MapFinder {
 public:
  MapFinder(const FeatureMap& map, const ScanToMapConfig& config) : map_(map), config_(config) {}

  bool line(const Eigen::Vector3f& x, LineConstraint& out) {
    if (!neighbourhood(map_.localEdges(), x)) return false;
    const auto& ev = hood_.eigen.eigenvalues();
    if (ev(2) < config_.line_eigen_ratio * ev(1)) return false;  // not a line
    out.point = hood_.mean;
    out.direction = hood_.eigen.eigenvectors().col(2);
    return true;
  }

  bool plane(const Eigen::Vector3f& x, PlaneConstraint& out) {
    if (!neighbourhood(map_.localPlanes(), x)) return false;
    const Eigen::Vector3d n = hood_.eigen.eigenvectors().col(0);
    const double offset = -n.dot(hood_.mean);
    for (const auto& p : hood_.points)
      if (std::abs(n.dot(p) + offset) > config_.plane_tolerance_m) return false;
    out.normal = n;
    out.offset = offset;
    return true;
  }

 private:
  bool neighbourhood(const registration::PointKdTree& tree, const Eigen::Vector3f& x) {
    const auto k = static_cast<std::size_t>(config_.neighbours);
    if (tree.knn(x, k, idx_, d2_) < k) return false;
    const float limit = config_.max_neighbour_distance_m * config_.max_neighbour_distance_m;
    if (d2_.back() > limit) return false;
    hood_.points.clear();
    hood_.mean.setZero();
    for (const auto i : idx_) {
      hood_.points.push_back(tree.point(i).cast<double>());
      hood_.mean += hood_.points.back();
    }
    hood_.mean /= static_cast<double>(k);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : hood_.points) cov += (p - hood_.mean) * (p - hood_.mean).transpose();
    hood_.eigen.computeDirect(cov / static_cast<double>(k));
    return true;
  }

  const FeatureMap& map_;
  const ScanToMapConfig& config_;
  std::vector<std::uint32_t> idx_;
  std::vector<float> d2_;
  Neighbourhood hood_;
};

}  // namespace

ScanToMapResult matchScanToMap(const std::vector<Eigen::Vector3f>& edges,
                               const std::vector<Eigen::Vector3f>& planes, const FeatureMap& map,
                               const Pose& guess, const ScanToMapConfig& config) {
  ScanToMapResult result;
  result.pose = guess;
  MapFinder finder(map, config);
  Constraints constraints;
  for (int it = 0; it < config.iterations; ++it) {
    collectConstraints(finder, edges, planes, result.pose.cast<float>(), constraints);
    const SolverStep step = gaussNewtonStep(constraints, result.pose, config.huber_m);
    result.iterations = it + 1;
    result.edge_matches = constraints.lines.size();
    result.plane_matches = constraints.planes.size();
    result.rms_m = step.rms_m;
    result.degenerate = step.degenerate;
    result.pose = step.pose;
    if (step.update_norm < config.converged_update) break;
  }
  return result;
}

}  // namespace dynalabel::odometry
