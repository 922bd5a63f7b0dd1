// Point-to-plane ICP and the pose refinement that makes recorded poses consistent with scans.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/geometry/voxel_filter.hpp"
#include "core/registration/point_to_plane_icp.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/synthetic_scenes.hpp"

namespace dynalabel::registration {
namespace {

test::SyntheticScene corridor() {
  test::SyntheticScene scene;
  scene.addBox({10, 4, 1.5}, {40, 0.3, 3});
  scene.addBox({10, -4, 1.5}, {40, 0.3, 3});
  for (int k = 0; k < 6; ++k) scene.addBox({2.0 + 4.0 * k, 3.0, 1.0}, {0.5, 0.5, 2.0});
  scene.addBox({6, -2.5, 0.5}, {1.0, 1.0, 1.0});
  scene.addBox({22, 0, 1.5}, {0.3, 8, 3});  // the corridor's end: constrains motion along it
  scene.walk({0, 0}, {10, 0});
  return scene;
}

TEST(PointToPlaneIcp, RecoversAKnownRigidMotion) {
  auto scene = corridor();
  const auto seq = scene.simulate(1);
  std::vector<Eigen::Vector3f> pts;
  const Scan s = seq->readScan(0);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.range(i) > 1.0f) pts.push_back(s.xyz[i]);
  const Pose motion = poseFromXyzRpy(0.25, -0.1, 0.03, 0.01, -0.005, 0.04);
  std::vector<Eigen::Vector3f> moved;
  for (const auto& p : pts) moved.push_back((motion.inverse() * p.cast<double>()).cast<float>());
  PlanarTarget target(voxelDownsample(pts, 0.15f));
  const IcpResult r = alignPointToPlane(voxelDownsample(moved, 0.4f), target, Pose::Identity());
  EXPECT_LT((r.target_from_source.translation() - motion.translation()).norm(), 0.01);
  EXPECT_LT(rotationAngle(r.target_from_source.inverse() * motion), 0.002);
  EXPECT_GT(r.correspondences, 500u);
}

/// The same scans with poses whose translations are too long by a factor (as in the real KITTI
/// sample).
class ScaledPoses : public InMemorySequence {
 public:
  ScaledPoses(const InMemorySequence& truth, double scale)
      : InMemorySequence(truth.sensor(), scans(truth, scale)) {}

 private:
  static std::vector<Scan> scans(const InMemorySequence& truth, double scale) {
    std::vector<Scan> out;
    const Eigen::Vector3d origin = truth.readScan(0).pose.translation();
    for (std::size_t i = 0; i < truth.size(); ++i) {
      Scan s = truth.readScan(i);
      s.pose.translation() = origin + scale * (s.pose.translation() - origin);
      out.push_back(s);
    }
    return out;
  }
};

TEST(TrajectoryRefinement, FixesInconsistentPosesAndKeepsGoodOnes) {
  auto scene = corridor();
  const auto truth = scene.simulate(12);
  RefinementOptions options;
  RefinementReport good;
  EXPECT_FALSE(refineTrajectoryIfInconsistent(*truth, options, good).has_value());
  EXPECT_LT(good.median_correction_m, options.auto_threshold_m);

  const ScaledPoses wrong(*truth, 1.6);  // 7 cm too far per 0.12 m scan step
  RefinementReport report;
  const auto refined = refineTrajectoryIfInconsistent(wrong, options, report);
  ASSERT_TRUE(refined.has_value());
  EXPECT_TRUE(report.refined);
  EXPECT_GT(report.median_correction_m, options.auto_threshold_m);
  double error_before = 0.0, error_after = 0.0;
  for (std::size_t i = 1; i < truth->size(); ++i) {
    const Pose t = truth->readScan(i - 1).pose.inverse() * truth->readScan(i).pose;
    const Pose w = wrong.readScan(i - 1).pose.inverse() * wrong.readScan(i).pose;
    const Pose r = (*refined)[i - 1].pose.inverse() * (*refined)[i].pose;
    error_before +=
        (w.translation() - t.translation()).norm() / static_cast<double>(truth->size() - 1);
    error_after +=
        (r.translation() - t.translation()).norm() / static_cast<double>(truth->size() - 1);
  }
  std::cout << "mean relative translation error: given " << error_before << " m, refined "
            << error_after << " m\n";
  EXPECT_GT(error_before, 0.06);
  EXPECT_LT(error_after, 0.4 * error_before);
}

TEST(TrajectoryRefinement, AModeChoosesBetweenCheckingRefiningAndTakingThePoses) {
  auto scene = corridor();
  const auto truth = scene.simulate(6);
  RefinementReport never;
  EXPECT_FALSE(refineTrajectoryInMode(*truth, "never", never).has_value());
  EXPECT_EQ(never.pairs_checked, 0u);
  RefinementReport automatic;  // consistent poses: checked and kept
  EXPECT_FALSE(refineTrajectoryInMode(*truth, "auto", automatic).has_value());
  EXPECT_GT(automatic.pairs_checked, 0u);
  EXPECT_FALSE(automatic.refined);
  RefinementReport always;  // refined all the same (how well: the test above)
  const auto refined = refineTrajectoryInMode(*truth, "always", always);
  ASSERT_TRUE(refined.has_value());
  EXPECT_TRUE(always.refined);
  EXPECT_EQ(always.pairs_checked, truth->size() - 1);
  ASSERT_EQ(refined->size(), truth->size());
  for (std::size_t i = 0; i < truth->size(); ++i)
    EXPECT_EQ((*refined)[i].stamp_ns, truth->stamp(i));
  EXPECT_TRUE(isRefinementMode("auto"));
  EXPECT_FALSE(isRefinementMode("sometimes"));
  RefinementReport unused;
  EXPECT_THROW(refineTrajectoryInMode(*truth, "sometimes", unused), Error);
}

}  // namespace
}  // namespace dynalabel::registration
