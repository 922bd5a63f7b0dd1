#include "core/registration/point_to_plane_icp.hpp"

#include "core/geometry/voxel_key.hpp"

#include <cmath>
#include <unordered_set>

#include <Eigen/Dense>

#include "core/registration/point_kd_tree.hpp"

namespace dynalabel::registration {
struct PlanarTarget::Impl {
  PointKdTree tree;
  const std::vector<Eigen::Vector3f>& points;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint8_t> has_normal;
  explicit Impl(std::vector<Eigen::Vector3f> p) : tree(std::move(p)), points(tree.points()) {}
};

PlanarTarget::PlanarTarget(std::vector<Eigen::Vector3f> points, int k)
    : impl_(std::make_unique<Impl>(std::move(points))) {
  const std::size_t n = impl_->points.size();
  impl_->normals.assign(n, Eigen::Vector3f::UnitZ());
  impl_->has_normal.assign(n, 0);
  std::vector<std::uint32_t> idx;
  std::vector<float> dist;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t found =
        impl_->tree.knn(impl_->points[i], static_cast<std::size_t>(k), idx, dist);
    if (found < 5 || dist[found - 1] > 1.0f) continue;  // too sparse for a plane
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (std::size_t j = 0; j < found; ++j) mean += impl_->points[idx[j]];
    mean /= static_cast<float>(found);
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (std::size_t j = 0; j < found; ++j) {
      const Eigen::Vector3f d = impl_->points[idx[j]] - mean;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(cov);
    const auto& ev = solver.eigenvalues();
    if (ev(0) > 0.2f * ev(1)) continue;  // not planar
    impl_->normals[i] = solver.eigenvectors().col(0);
    impl_->has_normal[i] = 1;
  }
}

PlanarTarget::~PlanarTarget() = default;
PlanarTarget::PlanarTarget(PlanarTarget&&) noexcept = default;
PlanarTarget& PlanarTarget::operator=(PlanarTarget&&) noexcept = default;

std::size_t PlanarTarget::size() const {
  return impl_->points.size();
}
const Eigen::Vector3f& PlanarTarget::point(std::size_t i) const {
  return impl_->points[i];
}
const Eigen::Vector3f& PlanarTarget::normal(std::size_t i) const {
  return impl_->normals[i];
}
bool PlanarTarget::hasNormal(std::size_t i) const {
  return impl_->has_normal[i] != 0;
}

std::int64_t PlanarTarget::nearest(const Eigen::Vector3f& p, float max_distance) const {
  return impl_->tree.nearest(p, max_distance);
}

IcpResult alignPointToPlane(const std::vector<Eigen::Vector3f>& source, const PlanarTarget& target,
                            const Pose& initial, const IcpOptions& options) {
  IcpResult result;
  Pose T = initial;
  for (int it = 0; it < options.max_iterations; ++it) {
    const float alpha =
        options.max_iterations > 1
            ? static_cast<float>(it) / static_cast<float>(options.max_iterations - 1)
            : 1.0f;
    const float max_d = options.max_correspondence_m +
                        alpha * (options.final_correspondence_m - options.max_correspondence_m);
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t used = 0;
    double sq = 0.0;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    for (const auto& s : source) {
      const Eigen::Vector3f p = R * s + t;
      const std::int64_t j = target.nearest(p, max_d);
      if (j < 0 || !target.hasNormal(static_cast<std::size_t>(j))) continue;
      const Eigen::Vector3d n = target.normal(static_cast<std::size_t>(j)).cast<double>();
      const double r = n.dot((p - target.point(static_cast<std::size_t>(j))).cast<double>());
      Eigen::Matrix<double, 6, 1> J;
      J.head<3>() = p.cast<double>().cross(n);  // left perturbation: d(R p) = -[p]x w
      J.tail<3>() = n;
      const double w = std::abs(r) <= options.huber_m ? 1.0 : options.huber_m / std::abs(r);
      H += w * J * J.transpose();
      g += w * J * r;
      sq += r * r;
      ++used;
    }
    result.iterations = it + 1;
    result.correspondences = used;
    if (used < 6) break;
    result.rms_m = std::sqrt(sq / static_cast<double>(used));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> info(H.bottomRightCorner<3, 3>());
    result.translation_conditioning =
        info.eigenvalues()(0) / std::max(info.eigenvalues()(2), 1e-12);
    const Eigen::Matrix<double, 6, 1> xi = H.ldlt().solve(-g);
    T = poseIncrement(xi) * T;
    if (xi.tail<3>().norm() < options.converged_translation_m && xi.head<3>().norm() < 1e-5) break;
  }
  result.target_from_source = T;
  return result;
}

}  // namespace dynalabel::registration
