// The poses residuals are taken along: refined by ICP where the recorded ones are off, so the
// static scene leaves no residual a model would take for motion.
#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/pipeline/residual_poses.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::pipeline {
namespace {

std::vector<Scan> staticTown(std::size_t scans) {
  const auto world = sim::buildTown({sim::Scenario::Static, 11, 3.0, {}});
  const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 11);
  std::vector<Scan> out;
  for (std::size_t k = 0; k < scans; ++k)
    out.push_back(lidar.simulate(k, 0.1 * static_cast<double>(k + 1)).scan);
  return out;
}

/// The same scans with each pose but the first off by a random motion, as a recording's poses
/// from odometry are.
std::vector<Scan> posesOff(std::vector<Scan> scans, double metres, double radians) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t k = 1; k < scans.size(); ++k)
    scans[k].pose = scans[k].pose * poseFromXyzRpy(metres * normal(rng), metres * normal(rng),
                                                   metres * normal(rng), radians * normal(rng),
                                                   radians * normal(rng), radians * normal(rng));
  return scans;
}

/// The share of the last scan's points whose residual against the scan `offset` before exceeds
/// 0.05 (a static scene: all of them would be false motion).
double staticResidualShare(const Sequence& sequence, int offset) {
  SequenceResiduals residuals(sequence, {offset}, ResidualForm::Span);
  const std::size_t last = sequence.size() - 1;
  const std::vector<float> r = residuals.of(last, sequence.readScan(last)).at(0);
  const auto above = std::count_if(r.begin(), r.end(), [](float v) { return v > 0.05f; });
  return static_cast<double>(above) / static_cast<double>(r.size());
}

TEST(ResidualPoses, RefinedPosesTakeTheFalseMotionOutOfAStaticScenesResiduals) {
  const std::vector<Scan> scans = staticTown(6);
  const InMemorySequence exact(SensorModel::os1_64(), scans);
  const InMemorySequence off(SensorModel::os1_64(), posesOff(scans, 0.1, 0.01));
  const ResidualPoses refined(off, {1, 3}, "always");
  ASSERT_TRUE(refined.refined());
  EXPECT_NE(refined.summary().find("poses refined"), std::string::npos) << refined.summary();
  for (const int offset : {1, 3}) {
    const double share_exact = staticResidualShare(exact, offset);
    const double share_off = staticResidualShare(off, offset);
    const double share_refined = staticResidualShare(refined.sequence(), offset);
    std::cout << "offset " << offset << ": static points above 0.05 with exact poses "
              << share_exact << ", poses off by 10 cm and 0.6 degrees " << share_off << ", refined "
              << share_refined << "\n";
    EXPECT_GT(share_off, 2.0 * share_exact) << offset;
    // ICP aligns consecutive scans; the motion over three is theirs chained, errors and all.
    if (offset == 1) {
      EXPECT_LT(share_refined, share_exact + 0.02);
    }
    EXPECT_LT(share_refined - share_exact, 0.5 * (share_off - share_exact)) << offset;
  }
}

TEST(ResidualPoses, NothingIsCheckedWhereNoResidualsOrNoRefinementAreAsked) {
  const std::vector<Scan> scans = staticTown(3);
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  for (const auto& [offsets, mode] :
       std::vector<std::pair<std::vector<int>, std::string>>{{{1}, "never"}, {{}, "always"}}) {
    const ResidualPoses poses(sequence, offsets, mode);
    EXPECT_FALSE(poses.refined());
    EXPECT_TRUE(poses.summary().empty());
    EXPECT_EQ(&poses.sequence(), &sequence);
  }
  const InMemorySequence without(SensorModel::os1_64(), {});  // no poses: the residuals refuse
  EXPECT_FALSE(ResidualPoses(without, {1}, "always").refined());
  EXPECT_THROW(ResidualPoses(sequence, {1}, "sometimes"), Error);
}

}  // namespace
}  // namespace dynalabel::pipeline
