// Trajectory metrics against hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/evaluation/trajectory_metrics.hpp"

namespace dynalabel::evaluation {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n poses along x, `step` metres apart.
std::vector<Pose> straightLine(std::size_t n, double step) {
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < n; ++i)
    poses.push_back(poseFromXyzRpy(step * static_cast<double>(i), 0, 0, 0, 0, 0));
  return poses;
}

TrajectoryEvalOptions segments(std::vector<double> lengths) {
  TrajectoryEvalOptions o;
  o.segment_lengths_m = std::move(lengths);
  return o;
}

TEST(TrajectoryMetrics, IdenticalTrajectoriesHaveNoError) {
  const auto gt = straightLine(50, 0.1);
  const auto e = evaluatePoses(gt, gt, segments({0.5, 1.0}));
  ASSERT_EQ(e.segments.size(), 2u);
  EXPECT_NEAR(e.path_length_m, 4.9, 1e-9);
  EXPECT_NEAR(e.mean_translation_percent, 0.0, 1e-9);
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(e.mapping_step_error_mean_m, 0.0, 1e-12);
}

TEST(TrajectoryMetrics, ScaleErrorGivesItsPercentageAtEveryLength) {
  const auto gt = straightLine(101, 0.125);    // exact in binary: no ties broken by rounding
  const auto est = straightLine(101, 0.1375);  // every step 10 % too long
  const auto e = evaluatePoses(est, gt, segments({0.5, 1.0, 2.0, 20.0}));
  // A segment of length L ends at the first pose strictly beyond L: L + 0.125 m, so the error
  // is 10 % * (L + 0.125) / L.
  EXPECT_EQ(e.segments[0].segments, 101u - 5u);
  EXPECT_NEAR(e.segments[0].translation_percent, 10.0 * 0.625 / 0.5, 1e-6);
  EXPECT_NEAR(e.segments[1].translation_percent, 10.0 * 1.125 / 1.0, 1e-6);
  EXPECT_NEAR(e.segments[2].translation_percent, 10.0 * 2.125 / 2.0, 1e-6);
  EXPECT_EQ(e.segments[3].segments, 0u);  // the path is only 12.5 m long
  EXPECT_NEAR(e.mean_translation_percent, (12.5 + 11.25 + 10.625) / 3.0, 1e-6);
  EXPECT_NEAR(e.mean_rotation_deg_per_m, 0.0, 1e-9);
}

TEST(TrajectoryMetrics, RotationErrorPerMetre) {
  const auto gt = straightLine(30, 0.5);
  std::vector<Pose> est;
  // The estimate turns 1 degree per step on the spot, walking the same distances.
  Pose p = Pose::Identity();
  for (std::size_t i = 0; i < gt.size(); ++i) {
    est.push_back(p);
    p = p * poseFromXyzRpy(0, 0, 0, 0, 0, kPi / 180.0);
    p.translation() = gt[std::min(i + 1, gt.size() - 1)].translation();
  }
  const auto e = evaluatePoses(est, gt, segments({1.0}));
  // A 1 m segment spans 3 steps (1.5 m > 1 m): 3 degrees over 1 m.
  EXPECT_NEAR(e.segments[0].rotation_deg_per_m, 3.0, 1e-6);
}

TEST(TrajectoryMetrics, AbsoluteErrorIsMeasuredAfterRigidAlignment) {
  std::vector<Pose> gt;
  for (int i = 0; i < 40; ++i)
    gt.push_back(
        poseFromXyzRpy(std::cos(0.1 * i) * 5, std::sin(0.1 * i) * 5, 0.02 * i, 0, 0, 0.1 * i));
  const Pose offset = poseFromXyzRpy(3, -2, 1, 0.1, -0.05, 0.7);
  std::vector<Pose> est;
  for (const auto& g : gt) est.push_back(offset * g);
  const Pose align = alignRigid(est, gt);
  EXPECT_TRUE((align * offset).isApprox(Pose::Identity(), 1e-9));
  EXPECT_NEAR(evaluatePoses(est, gt).ate_rmse_m, 0.0, 1e-9);

  // Alternating lateral offsets of +-d cannot be aligned away: RMSE d.
  std::vector<Pose> noisy = gt;
  for (std::size_t i = 0; i < noisy.size(); ++i)
    noisy[i].translation().z() += (i % 2 ? 0.05 : -0.05);
  const auto e = evaluatePoses(noisy, gt);
  EXPECT_NEAR(e.ate_rmse_m, 0.05, 1e-3);
  EXPECT_NEAR(e.ate_max_m, 0.05, 2e-3);
}

TEST(TrajectoryMetrics, StepErrorsSeparateTheJumpsAtMappingScans) {
  const auto gt = straightLine(41, 0.1);
  std::vector<Pose> est = gt;
  // A jump of 0.2 m sideways at every 10th scan, carried on from there.
  double y = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    if (i > 0 && i % 10 == 0) y += 0.2;
    est[i].translation().y() += y;
  }
  TrajectoryEvalOptions o;
  o.mapping_period = 10;
  const auto e = evaluatePoses(est, gt, o);
  EXPECT_NEAR(e.mapping_step_error_mean_m, 0.2, 1e-9);
  EXPECT_NEAR(e.other_step_error_mean_m, 0.0, 1e-9);
}

TEST(TrajectoryMetrics, AssociatesByStampWithInterpolation) {
  std::vector<StampedPose> truth, estimate;
  for (int i = 0; i < 10; ++i)
    truth.push_back({i * 100'000'000LL, poseFromXyzRpy(0.1 * i, 0, 0, 0, 0, 0)});
  for (int i = 0; i < 9; ++i)
    estimate.push_back(
        {i * 100'000'000LL + 50'000'000LL, poseFromXyzRpy(0.1 * i + 0.05, 0, 0, 0, 0, 0)});
  const auto pairs = associate(Trajectory(estimate), Trajectory(truth), false);
  ASSERT_EQ(pairs.truth.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_TRUE(pairs.truth[i].isApprox(pairs.estimate[i], 1e-9));
  EXPECT_THROW(associate(Trajectory(truth), Trajectory(estimate), true), Error);
  EXPECT_THROW(evaluatePoses({Pose::Identity()}, {Pose::Identity()}), Error);
}

TEST(TrajectoryMetrics, KittiSegmentsStartEveryTenthPose) {
  const auto gt = straightLine(2001, 0.5);
  const auto est = straightLine(2001, 0.505);
  TrajectoryEvalOptions o;
  o.segment_lengths_m = kittiSegmentLengths();
  o.start_step = 10;
  const auto e = evaluatePoses(est, gt, o);
  ASSERT_EQ(e.segments.size(), 8u);
  // 100 m: ends at 100.5 m, starts 0, 10, ..., while first + 201 < 2001.
  EXPECT_EQ(e.segments[0].segments, 180u);
  EXPECT_NEAR(e.segments[0].translation_percent, 1.0 * 100.5 / 100.0, 1e-6);
}

}  // namespace
}  // namespace dynalabel::evaluation
