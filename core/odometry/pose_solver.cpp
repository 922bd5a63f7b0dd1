#include "core/odometry/pose_solver.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace dynalabel::odometry {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

double huberWeight(double r, double delta) {
  const double a = std::abs(r);
  return a <= delta ? 1.0 : delta / a;
}

// Left perturbation x' = R(w) x + v: dx'/dw = -[x]x, dx'/dv = I.
Eigen::Matrix<double, 3, 6> pointJacobian(const Eigen::Vector3d& x) {
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() << 0, x.z(), -x.y(), -x.z(), 0, x.x(), x.y(), -x.x(), 0;
  J.rightCols<3>().setIdentity();
  return J;
}

}  // namespace

double distanceToLine(const Eigen::Vector3d& x, const LineConstraint& line) {
  const Eigen::Vector3d d = x - line.point;
  return (d - line.direction * line.direction.dot(d)).norm();
}

double distanceToPlane(const Eigen::Vector3d& x, const PlaneConstraint& plane) {
  return plane.normal.dot(x) + plane.offset;
}

SolverStep gaussNewtonStep(const Constraints& constraints, const Pose& pose, double huber_m,
                           double degeneracy_ratio) {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double squared = 0.0;
  for (const auto& line : constraints.lines) {
    const Eigen::Vector3d x = pose * line.source;
    // Residual: the component of (x - point) orthogonal to the line.
    const Eigen::Matrix3d P =
        Eigen::Matrix3d::Identity() - line.direction * line.direction.transpose();
    const Eigen::Vector3d r = P * (x - line.point);
    const double w = huberWeight(r.norm(), huber_m);
    const Eigen::Matrix<double, 3, 6> J = P * pointJacobian(x);
    H += w * J.transpose() * J;
    g += w * J.transpose() * r;
    squared += r.squaredNorm();
  }
  for (const auto& plane : constraints.planes) {
    const Eigen::Vector3d x = pose * plane.source;
    const double r = distanceToPlane(x, plane);
    const double w = huberWeight(r, huber_m);
    const Eigen::Matrix<double, 1, 6> J = plane.normal.transpose() * pointJacobian(x);
    H += w * J.transpose() * J;
    g += w * J.transpose() * r;
    squared += r * r;
  }
  SolverStep step;
  step.pose = pose;
  if (constraints.size() < 6) return step;
  step.rms_m = std::sqrt(squared / static_cast<double>(constraints.size()));
  // Solve in the eigenbasis and drop unobserved directions (Zhang, Kaess & Singh 2016).
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(H);
  const Vector6d lambda = eig.eigenvalues();
  const Vector6d b = eig.eigenvectors().transpose() * (-g);
  Vector6d y = Vector6d::Zero();
  const double floor = degeneracy_ratio * lambda(5);
  for (int i = 0; i < 6; ++i) {
    if (lambda(i) > floor && lambda(i) > 0.0)
      y(i) = b(i) / lambda(i);
    else
      step.degenerate = true;
  }
  const Vector6d xi = eig.eigenvectors() * y;
  step.update_norm = xi.norm();
  step.pose = poseIncrement(xi) * pose;
  return step;
}

}  // namespace dynalabel::odometry
