#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/io/doals_indices.hpp"
#include "core/io/kitti_files.hpp"
#include "core/io/trajectory_io.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {

Trajectory sampleTrajectory() {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 5; ++i)
    poses.push_back({1'600'000'000'000'000'000LL + i * 100'000'000LL,
                     poseFromXyzRpy(0.3 * i, -0.1 * i, 0.02 * i, 0.01 * i, -0.02 * i, 0.2 * i)});
  return Trajectory(std::move(poses));
}

TEST(TrajectoryIo, TumRoundTripKeepsStampsAndPoses) {
  test::TempDir tmp;
  const Trajectory t = sampleTrajectory();
  const auto path = (tmp / "t.tum").string();
  io::writeTrajectory(path, t, io::TrajectoryFormat::Tum);
  EXPECT_EQ(io::guessTrajectoryFormat(path), io::TrajectoryFormat::Tum);
  const Trajectory back = io::readTrajectory(path, io::TrajectoryFormat::Tum);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(back[i].stamp_ns - t[i].stamp_ns), 0.0,
                1000.0);  // 1 us in a 1.6e9 s stamp
    EXPECT_TRUE(back[i].pose.isApprox(t[i].pose, 1e-8));
  }
}

TEST(TrajectoryIo, KittiRoundTripKeepsPoses) {
  test::TempDir tmp;
  const Trajectory t = sampleTrajectory();
  const auto path = (tmp / "poses.txt").string();
  io::writeTrajectory(path, t, io::TrajectoryFormat::Kitti);
  EXPECT_EQ(io::guessTrajectoryFormat(path), io::TrajectoryFormat::Kitti);
  std::vector<std::int64_t> stamps;
  for (const auto& p : t.poses()) stamps.push_back(p.stamp_ns);
  const Trajectory back = io::readTrajectory(path, io::TrajectoryFormat::Kitti, stamps);
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(back[i].pose.isApprox(t[i].pose, 1e-8));
}

TEST(TrajectoryIo, MalformedTumLineNamesTheLine) {
  try {
    io::parseTumTrajectory("# header\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "x.tum");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.tum:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::parseTumTrajectory("0 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n", "x.tum"), Error);
  EXPECT_THROW(io::parseTumTrajectory("0 0 0 0 0 0 0 3\n", "x.tum"), Error);
}

TEST(DoalsIndices, RoundTripAndErrors) {
  io::DoalsIndices in{{1000, {1, 5, 9}}, {2000, {}}, {3000, {0}}};
  const auto back = io::parseDoalsIndices(io::formatDoalsIndices(in), "indices.csv");
  EXPECT_EQ(back, in);
  EXPECT_THROW(io::parseDoalsIndices("1000,1,x\n", "indices.csv"), Error);
  EXPECT_THROW(io::parseDoalsIndices("1000,1\n1000,2\n", "indices.csv"), Error);
  EXPECT_THROW(io::parseDoalsIndices("1000,-3\n", "indices.csv"), Error);
  Scan s = test::makeTestScan(10, 1);
  s.xyz[4].setZero();
  const Labels l = io::labelsFromIndices({1, 5}, s, "gt");
  EXPECT_EQ(label::classOf(l[1]), label::kMoving);
  EXPECT_EQ(label::classOf(l[0]), label::kStatic);
  EXPECT_EQ(label::classOf(l[4]), label::kUnlabeled);
  EXPECT_EQ(io::indicesFromLabels(l), (std::vector<std::uint32_t>{1, 5}));
  EXPECT_THROW(io::labelsFromIndices({10}, s, "gt"), Error);
}

}  // namespace
}  // namespace dynalabel
