#include "core/odometry/feature_cloud_ops.hpp"

#include "core/geometry/voxel_key.hpp"

#include <cmath>
#include <unordered_set>

namespace dynalabel::odometry {

std::vector<Eigen::Vector3f> undistort(const FeatureCloud& cloud, const Pose& sweep_motion,
                                       double period_s) {
  std::vector<Eigen::Vector3f> out(cloud.size());
  // Constant angular velocity: the rotation vector scales with time (also before the stamp).
  const Eigen::AngleAxisd rotation(sweep_motion.linear());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double alpha = static_cast<double>(cloud.time[i]) / period_s;
    const Eigen::Matrix3f R = Eigen::AngleAxisd(alpha * rotation.angle(), rotation.axis())
                                  .toRotationMatrix()
                                  .cast<float>();
    const Eigen::Vector3f t = (alpha * sweep_motion.translation()).cast<float>();
    out[i] = R * cloud.points[i] + t;
  }
  return out;
}

}  // namespace dynalabel::odometry
