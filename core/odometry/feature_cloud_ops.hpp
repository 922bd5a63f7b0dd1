#pragma once
// Operations on feature clouds shared by both LOAM matching steps: motion undistortion with
// the estimated sweep motion, and thinning to one point per voxel.
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.hpp"
#include "core/odometry/loam_features.hpp"

namespace dynalabel::odometry {

/// Re-expresses measured feature points in the sensor frame at the scan stamp, assuming the
/// sensor keeps moving by `sweep_motion` (pose of the next stamp's frame in this one) per
/// `period_s`: a point measured t seconds after the stamp moves by interpolate(I, motion, t/T).
std::vector<Eigen::Vector3f> undistort(const FeatureCloud& cloud, const Pose& sweep_motion,
                                       double period_s);

}  // namespace dynalabel::odometry
