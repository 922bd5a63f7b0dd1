#include <cmath>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/geometry/pose.hpp"
#include "core/geometry/trajectory.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel {
namespace {

TEST(Pose, InterpolationIsLinearInTranslationAndSlerpInRotation) {
  const Pose a = poseFromXyzRpy(0, 0, 0, 0, 0, 0);
  const Pose b = poseFromXyzRpy(2, 4, 0, 0, 0, 1.0);
  const Pose mid = interpolate(a, b, 0.5);
  EXPECT_NEAR((mid.translation() - Eigen::Vector3d(1, 2, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotationAngle(a.inverse() * mid), 0.5, 1e-9);
  // Beyond b the same constant velocity continues.
  const Pose ahead = interpolate(a, b, 1.5);
  EXPECT_NEAR(ahead.translation().x(), 3.0, 1e-12);
  EXPECT_NEAR(rotationAngle(a.inverse() * ahead), 1.5, 1e-9);
}

TEST(Trajectory, InterpolatesBetweenAndExtrapolatesOnlyWhenAsked) {
  Trajectory t(
      {{0, poseFromXyzRpy(0, 0, 0, 0, 0, 0)}, {100'000'000, poseFromXyzRpy(1, 0, 0, 0, 0, 0)}});
  EXPECT_NEAR(t.at(25'000'000)->translation().x(), 0.25, 1e-12);
  EXPECT_FALSE(t.at(100'000'001).has_value());  // no silent extrapolation
  EXPECT_NEAR(t.at(150'000'000, 50'000'000)->translation().x(), 1.5, 1e-12);
  EXPECT_FALSE(t.at(300'000'001, 50'000'000).has_value());
  EXPECT_FALSE(Trajectory().at(0).has_value());
}

TEST(Trajectory, ExtendsAtTheVelocityOfTheNearestInterval) {
  // 1 m/s along x, then 3 m/s: the end is extended at 3 m/s, the start at 1 m/s.
  const Trajectory t({{0, poseFromXyzRpy(0, 0, 0, 0, 0, 0)},
                      {100'000'000, poseFromXyzRpy(0.1, 0, 0, 0, 0, 0)},
                      {200'000'000, poseFromXyzRpy(0.4, 0, 0, 0, 0, 0)}});
  const Trajectory e = t.extendedTo(-50'000'000, 300'000'000);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_NEAR(e.at(-50'000'000)->translation().x(), -0.05, 1e-9);
  EXPECT_NEAR(e.at(300'000'000)->translation().x(), 0.7, 1e-9);
  EXPECT_NEAR(e.at(250'000'000)->translation().x(), 0.55, 1e-9);
  // Inside the span nothing changes, and a span already covered adds no pose.
  EXPECT_NEAR(e.at(150'000'000)->translation().x(), 0.25, 1e-9);
  EXPECT_EQ(t.extendedTo(0, 200'000'000).size(), 3u);
  EXPECT_THROW(Trajectory().extendedTo(0, 1), Error);
}

TEST(Trajectory, RejectsStampsThatDoNotIncrease) {
  EXPECT_THROW(Trajectory({{5, Pose::Identity()}, {5, Pose::Identity()}}), Error);
}

/// Raw points of a static world point set seen by a sensor moving during the sweep.
Scan distortedScan(const std::vector<Eigen::Vector3d>& world, const Trajectory& motion) {
  Scan scan;
  scan.stamp_ns = 0;
  scan.resize(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const double tau = 0.1 * static_cast<double>(i) / static_cast<double>(world.size());
    const Pose at = *motion.at(static_cast<std::int64_t>(tau * 1e9));
    scan.time[i] = static_cast<float>(tau);
    scan.xyz[i] = (at.inverse() * world[i]).cast<float>();
  }
  return scan;
}

TEST(Deskew, RecoversTheSceneAtTheScanStamp) {
  // 1.5 m/s forward while turning at 60 deg/s: the raw sweep is smeared by 15 cm and 6 deg.
  const Trajectory motion({{0, poseFromXyzRpy(0, 0, 1.7, 0, 0, 0)},
                           {100'000'000, poseFromXyzRpy(0.15, 0, 1.7, 0, 0, 0.1047)}});
  std::vector<Eigen::Vector3d> world;
  for (int k = 0; k < 2000; ++k) {
    const double a = 6.283185307 * k / 2000.0;
    world.emplace_back(10.0 * std::cos(a), 10.0 * std::sin(a), 0.5);
  }
  Scan scan = distortedScan(world, motion);
  const Pose reference = *motion.at(0);
  double raw_error = 0.0;
  for (std::size_t i = 0; i < world.size(); ++i)
    raw_error =
        std::max(raw_error, (scan.xyz[i].cast<double>() - reference.inverse() * world[i]).norm());
  deskew(scan, motion);
  double error = 0.0;
  for (std::size_t i = 0; i < world.size(); ++i)
    error = std::max(error, (scan.xyz[i].cast<double>() - reference.inverse() * world[i]).norm());
  EXPECT_GT(raw_error, 0.5);
  EXPECT_LT(error, 0.005);
}

TEST(Deskew, FailsWhenTheTrajectoryDoesNotCoverTheSweep) {
  Scan scan;
  scan.resize(1);
  scan.stamp_ns = 10'000'000'000LL;
  scan.xyz[0] = {1, 0, 0};
  const Trajectory far_away({{0, Pose::Identity()}, {100'000'000, Pose::Identity()}});
  EXPECT_THROW(deskew(scan, far_away), Error);
}

}  // namespace
}  // namespace dynalabel
