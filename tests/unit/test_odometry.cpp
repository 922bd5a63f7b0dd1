// LOAM: features on constructed geometry, recovery of a known motion, the dynamic-aware feature
// filter and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>
#include <tuple>

#include "core/common/error.hpp"
#include "core/evaluation/trajectory_metrics.hpp"
#include "core/odometry/loam.hpp"
#include "core/odometry/odometry_run.hpp"
#include "core/scan/labels.hpp"
#include "tests/support/synthetic_scenes.hpp"

namespace dynalabel::odometry {
namespace {

struct BoxSpec {
  Eigen::Vector3f center, size;
};

// A room-sized scene: three walls (two meeting in a corner ahead) and a row of pillars.
const std::vector<BoxSpec>& cornerBoxes() {
  static const std::vector<BoxSpec> boxes = [] {
    std::vector<BoxSpec> b{
        {{12, 3, 2}, {0.4f, 14, 4}}, {{5, 10, 2}, {14, 0.4f, 4}}, {{4, -6, 2}, {8, 0.4f, 4}}};
    for (int k = 0; k < 4; ++k) b.push_back({{2.0f + 2.5f * k, 3.5f, 1.5f}, {0.4f, 0.4f, 3.0f}});
    return b;
  }();
  return boxes;
}

test::SyntheticScene cornerScene(double walk_speed) {
  test::SyntheticScene scene;
  for (const auto& box : cornerBoxes())
    scene.addBox(box.center.cast<double>(), box.size.cast<double>());
  scene.walk({0, 0}, {10, 0}, walk_speed);
  return scene;
}

// How many surfaces of the scene (the ground and the box faces) pass within `tolerance` of p.
int surfacesNear(const Eigen::Vector3f& p, float tolerance) {
  int n = std::abs(p.z()) < tolerance ? 1 : 0;
  for (const auto& box : cornerBoxes())
    for (int axis = 0; axis < 3; ++axis)
      for (const float side : {-0.5f, 0.5f}) {
        if (std::abs(p[axis] - (box.center[axis] + side * box.size[axis])) > tolerance) continue;
        bool inside = true;
        for (int other = 0; other < 3; ++other)
          if (other != axis)
            inside = inside &&
                     std::abs(p[other] - box.center[other]) <= 0.5f * box.size[other] + tolerance;
        n += inside ? 1 : 0;
      }
  return n;
}

TEST(RingCurvature, IsZeroOnAStraightRunAndLargeAtACorner) {
  std::vector<Eigen::Vector3f> ring;
  for (int k = 0; k <= 10; ++k) ring.emplace_back(5.0f, -1.0f + 0.1f * k, 0.0f);  // a straight wall
  EXPECT_NEAR(ringCurvature(ring, 5, 5), 0.0, 1e-9);
  std::vector<Eigen::Vector3f> corner;
  for (int k = 0; k <= 5; ++k) corner.emplace_back(5.0f, -0.5f + 0.1f * k, 0.0f);
  for (int k = 1; k <= 5; ++k) corner.emplace_back(5.0f - 0.1f * k, 0.0f, 0.0f);
  // Sum of (X_j - X_i): along the wall 5 * (-0.3, 0), away from it 5 * (-0.3, 0) in x.
  const double c = ringCurvature(corner, 5, 5);
  EXPECT_NEAR(c, std::pow(1.5, 2) + std::pow(1.5, 2), 1e-4);
}

TEST(LoamFeatures, ACornerGivesEdgesAndWallsGivePlanes) {
  const auto sequence = cornerScene(0.0).simulate(1, 0.005);
  const Scan scan = sequence->readScan(0);
  const ScanFeatures f = extractFeatures(scan, FeatureConfig{});
  ASSERT_GT(f.sharp.size(), 20u);
  ASSERT_GT(f.flat.size(), 200u);
  EXPECT_GE(f.less_sharp.size(), f.sharp.size());
  EXPECT_GE(f.less_flat.size(), f.flat.size());

  // Features are in the sensor frame (the sensor sways and turns a little even standing).
  const Eigen::Isometry3f to_world = scan.pose.cast<float>();
  // Sharp points sit where two surfaces meet (box edges, wall feet); flat points on a surface.
  std::size_t on_edges = 0, on_surfaces = 0;
  for (const auto& p : f.sharp.points) on_edges += surfacesNear(to_world * p, 0.15f) >= 2 ? 1 : 0;
  for (const auto& p : f.flat.points) on_surfaces += surfacesNear(to_world * p, 0.1f) >= 1 ? 1 : 0;
  EXPECT_GT(static_cast<double>(on_edges), 0.9 * static_cast<double>(f.sharp.size()));
  EXPECT_GT(static_cast<double>(on_surfaces), 0.98 * static_cast<double>(f.flat.size()));
  // ...and no flat point on an edge of the pillars nearby (the kernel straddles two faces).
  std::size_t flat_on_pillar_edges = 0;
  for (const auto& p : f.flat.points) {
    const Eigen::Vector3f w = to_world * p;
    flat_on_pillar_edges +=
        (w.norm() < 8.0f && surfacesNear(w, 0.03f) >= 2 && w.z() > 0.3f) ? 1 : 0;
  }
  EXPECT_EQ(flat_on_pillar_edges, 0u);
}

TEST(ScanToScan, RecoversAKnownRigidMotion) {
  Scan scan = cornerScene(0.0).simulate(1, 0.005)->readScan(0);
  std::fill(scan.time.begin(), scan.time.end(), 0.0f);  // no sweep motion in this test
  const Pose motion = poseFromXyzRpy(0.12, -0.04, 0.01, 0.004, -0.003, 0.02);
  Scan moved = scan;
  const Eigen::Isometry3f inverse = motion.inverse().cast<float>();
  for (auto& p : moved.xyz) p = inverse * p;

  const ScanFeatures previous = extractFeatures(scan, FeatureConfig{});
  const ScanFeatures current = extractFeatures(moved, FeatureConfig{});
  const ScanToScanTarget target(previous.less_sharp.points, previous.less_sharp.ring,
                                previous.less_flat.points, previous.less_flat.ring);
  const ScanToScanResult r =
      matchScanToScan(current, target, Pose::Identity(), 0.1, ScanToScanConfig{});
  EXPECT_LT((r.motion.translation() - motion.translation()).norm(), 0.01);
  EXPECT_LT(rotationAngle(r.motion.inverse() * motion), 0.002);
  EXPECT_GT(r.plane_matches, 100u);
  EXPECT_FALSE(r.degenerate);
}

TEST(Loam, FollowsAWalkThroughTheScene) {
  const auto sequence = cornerScene(1.2).simulate(40, 0.01);
  Loam loam(LoamConfig{}, sequence->readScan(0).pose);
  double worst = 0.0;
  std::size_t mapped = 0;
  for (std::size_t i = 0; i < sequence->size(); ++i) {
    const Scan scan = sequence->readScan(i);
    const LoamStep step = loam.process(scan);
    worst = std::max(worst, (step.pose.translation() - scan.pose.translation()).norm());
    mapped += step.mapped ? 1 : 0;
  }
  // 4.7 m walked with gait sway and bob: a few centimetres of drift at most.
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(mapped, 4u);
  EXPECT_GT(loam.map().planeCount(), 1000u);
}

TEST(Loam, FindsAFastFirstStepWithoutAVelocityToStartFrom) {
  // A sensor moving 12 m/s from the first scan on (a car on a highway): the first step is
  // 1.2 m, beyond the fine correspondence search of a zero-velocity start.
  const auto sequence = cornerScene(12.0).simulate(4, 0.01);
  Loam loam(LoamConfig{}, sequence->readScan(0).pose);
  std::vector<Pose> poses;
  for (std::size_t i = 0; i < sequence->size(); ++i)
    poses.push_back(loam.process(sequence->readScan(i)).pose);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose truth = sequence->readScan(i - 1).pose.inverse() * sequence->readScan(i).pose;
    const Pose estimate = poses[i - 1].inverse() * poses[i];
    std::cout << "step " << i << ": true " << truth.translation().norm() << " m, estimated "
              << estimate.translation().norm() << " m\n";
    EXPECT_NEAR(truth.translation().norm(), 1.2, 0.1);
    EXPECT_LT((estimate.translation() - truth.translation()).norm(), 0.05) << "step " << i;
  }
}

TEST(DynamicAwareFeatures, DropEveryFeatureTouchingADynamicPoint) {
  auto scene = cornerScene(0.0);
  scene.addMovingBox({6, -3, 0.9}, {6, 3, 0.9}, {0.6, 0.6, 1.8}, 1.4);
  const auto sequence = scene.simulate(3, 0.005);
  const Scan scan = sequence->readScan(2);
  const Labels labels = *sequence->readLabels(2);
  std::vector<std::uint8_t> dynamic(scan.size());
  std::set<std::tuple<float, float, float>> moving_points;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    dynamic[i] = label::isMoving(labels[i]) ? 1 : 0;
    if (dynamic[i]) moving_points.insert({scan.xyz[i].x(), scan.xyz[i].y(), scan.xyz[i].z()});
  }
  ASSERT_GT(moving_points.size(), 200u);

  const ScanFeatures standard = extractFeatures(scan, FeatureConfig{});
  const ScanFeatures aware = extractFeatures(scan, FeatureConfig{}, &dynamic);
  EXPECT_GT(aware.discarded_edges + aware.discarded_planes, 0u);
  EXPECT_EQ(aware.discarded.size(), aware.discarded_edges + aware.discarded_planes);
  auto on_mover = [&](const FeatureCloud& cloud) {
    std::size_t n = 0;
    for (const auto& p : cloud.points) n += moving_points.count({p.x(), p.y(), p.z()});
    return n;
  };
  EXPECT_GT(on_mover(standard.less_sharp) + on_mover(standard.less_flat), 0u);
  EXPECT_EQ(on_mover(aware.sharp) + on_mover(aware.less_sharp) + on_mover(aware.flat) +
                on_mover(aware.less_flat),
            0u);
  // Features are detected on the full cloud: static ones are the same with or without labels
  // (no false edges at the removed object's border), only fewer.
  EXPECT_LE(aware.less_sharp.size(), standard.less_sharp.size());
  std::set<std::tuple<float, float, float>> standard_edges;
  for (const auto& p : standard.less_sharp.points) standard_edges.insert({p.x(), p.y(), p.z()});
  for (const auto& p : aware.less_sharp.points)
    EXPECT_EQ(standard_edges.count({p.x(), p.y(), p.z()}), 1u);

  std::vector<std::uint8_t> everything(scan.size(), 1);
  const ScanFeatures none = extractFeatures(scan, FeatureConfig{}, &everything);
  EXPECT_EQ(none.less_sharp.size() + none.less_flat.size(), 0u);
}

TEST(OdometryRun, IsDeterministicAndCountsDiscardedFeatures) {
  auto scene = cornerScene(1.0);
  scene.addMovingBox({6, -3, 0.9}, {6, 3, 0.9}, {0.6, 0.6, 1.8}, 1.4);
  const auto sequence = scene.simulate(15, 0.01);
  const LabelLookup gt = [&](std::size_t i) { return sequence->readLabels(i); };
  OdometryOptions options;
  options.threads = 1;
  const OdometryRun a = runOdometry(*sequence, gt, options, {});
  const OdometryRun b = runOdometry(*sequence, gt, options, {});
  options.threads = 0;
  const OdometryRun c = runOdometry(*sequence, gt, options, {});
  ASSERT_EQ(a.trajectory.size(), 15u);
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_TRUE(a.trajectory[i].pose.isApprox(b.trajectory[i].pose, 0.0));
    EXPECT_TRUE(a.trajectory[i].pose.isApprox(c.trajectory[i].pose, 0.0));
  }
  EXPECT_TRUE(a.dynamic_aware);
  std::size_t discarded = 0;
  for (const auto& s : a.steps) discarded += s.discarded_edges + s.discarded_planes;
  EXPECT_GT(discarded, 0u);
  EXPECT_EQ(a.scans_without_labels, 0u);

  const OdometryRun standard = runOdometry(*sequence, {}, options, {});
  EXPECT_FALSE(standard.dynamic_aware);
  for (const auto& s : standard.steps) EXPECT_EQ(s.discarded_edges + s.discarded_planes, 0u);
}

TEST(OdometryRun, DeskewPassesUndoTheDistortionOfAHandHeldGait) {
  // The gait's pitch, roll and sway change the velocity within a sweep; online LOAM undistorts
  // each sweep at the velocity of the interval before. Later passes use the motion estimated
  // over the sweep itself.
  const auto sequence = cornerScene(1.2).simulate(40, 0.01);
  OdometryOptions options;
  auto relativeError = [&](int passes) {
    options.deskew_passes = passes;
    const OdometryRun run = runOdometry(*sequence, {}, options, {});
    EXPECT_EQ(run.deskew_passes, passes);
    return evaluation::evaluateTrajectory(run.trajectory, sequence->trajectory())
        .mean_translation_percent;
  };
  const double online = relativeError(1), refined = relativeError(3);
  std::cout << "relative translation error: online " << online << " %, three passes " << refined
            << " %\n";
  EXPECT_LT(refined, 0.8 * online);
  options.deskew_passes = 0;
  EXPECT_THROW(runOdometry(*sequence, {}, options, {}), Error);
}

TEST(OdometryRun, RejectsLabelsOfTheWrongSize) {
  const auto sequence = cornerScene(1.0).simulate(2, 0.01);
  const LabelLookup wrong = [](std::size_t) { return Labels(10, 0); };
  EXPECT_THROW(runOdometry(*sequence, wrong, OdometryOptions{}, {}), Error);
}

}  // namespace
}  // namespace dynalabel::odometry
