#include "core/geometry/pose.hpp"

#include <algorithm>
#include <cmath>

namespace dynalabel {

Pose interpolate(const Pose& a, const Pose& b, double alpha) {
  const Eigen::Quaterniond qa(a.rotation());
  const Eigen::Quaterniond qb(b.rotation());
  Eigen::Quaterniond q;
  if (alpha >= 0.0 && alpha <= 1.0) {
    q = qa.slerp(alpha, qb);
  } else {
    // Extrapolate the relative rotation: qa * (qa^-1 qb)^alpha.
    const Eigen::AngleAxisd delta(qa.inverse() * qb);
    q = qa * Eigen::Quaterniond(Eigen::AngleAxisd(delta.angle() * alpha, delta.axis()));
  }
  Pose out = Pose::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = (1.0 - alpha) * a.translation() + alpha * b.translation();
  return out;
}

double rotationAngle(const Pose& pose) {
  const double c = (pose.linear().trace() - 1.0) * 0.5;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Pose poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

Pose poseIncrement(const Eigen::Matrix<double, 6, 1>& xi) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d w = xi.head<3>();
  const double angle = w.norm();
  if (angle > 1e-12) p.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  p.translation() = xi.tail<3>();
  return p;
}

}  // namespace dynalabel
