#pragma once
// Rigid transforms. A Pose is world <- frame (it maps frame coordinates into the world).
#include <Eigen/Geometry>

namespace dynalabel {

using Pose = Eigen::Isometry3d;

/// Pose between a (alpha = 0) and b (alpha = 1): linear in translation, slerp in rotation.
/// alpha outside [0, 1] extrapolates with the same constant velocity.
Pose interpolate(const Pose& a, const Pose& b, double alpha);

/// Rotation angle of a pose in radians (0..pi).
double rotationAngle(const Pose& pose);

/// Builds a pose from translation and roll/pitch/yaw (radians, applied yaw * pitch * roll).
Pose poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);

/// The small update of Gauss-Newton solvers: rotation vector xi[0..2] (radians), then the
/// translation xi[3..5] (metres), as R(xi_w) x + xi_t.
Pose poseIncrement(const Eigen::Matrix<double, 6, 1>& xi);

}  // namespace dynalabel
