// DOALS bags: real ROS 1 bag files written with rosbag_storage and read back.
#include <filesystem>

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/doals_indices.hpp"
#include "core/io/rosbag/doals_bag.hpp"
#include "core/io/rosbag/pointcloud2.hpp"
#include "core/io/rosbag/transform_tree.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;

/// An Ouster-like scan: points on some pixels of the 64 x 2048 grid.
Scan ousterScan(std::int64_t stamp_ns, double x_offset) {
  const SensorModel& os1 = SensorModel::os1_64();
  Scan s;
  s.stamp_ns = stamp_ns;
  s.pose = poseFromXyzRpy(x_offset, 0.0, 1.5, 0.0, 0.0, 0.1);
  for (int r = 0; r < 64; r += 3)
    for (int c = 0; c < 2048; c += 5) {
      const Eigen::Vector3d d = os1.beamDirection(r, c);
      s.xyz.push_back((d * (4.0 + 0.001 * c)).cast<float>());
      s.intensity.push_back(static_cast<float>(r));
      s.time.push_back(static_cast<float>(os1.timeOfColumn(c)));
      s.ring.push_back(static_cast<std::uint16_t>(r));
      s.column.push_back(static_cast<std::uint16_t>(c));
    }
  return s;
}

TEST(DoalsBag, WrittenBagReadsBackWithPosesAndGroundTruth) {
  test::TempDir tmp;
  const fs::path bag_path = tmp / "seq.bag";
  io::DoalsIndices indices;
  std::vector<Scan> scans;
  {
    io::DoalsBagWriter writer(bag_path, SensorModel::os1_64());
    for (int i = 0; i < 3; ++i) {
      scans.push_back(ousterScan(1'600'000'000'000'000'000LL + i * 100'000'000LL, 0.12 * i));
      const auto bag_index = writer.writeScan(scans.back());
      if (i != 1) indices[scans.back().stamp_ns] = {bag_index[0], bag_index[17]};
    }
  }
  test::writeText(tmp / "indices.csv", io::formatDoalsIndices(indices));
  const auto seq = openSequence(bag_path.string());
  EXPECT_EQ(seq->info().format, "doals-bag");
  EXPECT_EQ(seq->info().sensor, "os1-64");
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_TRUE(seq->info().has_poses);
  EXPECT_EQ(seq->info().labelled_scans, 2u);
  EXPECT_EQ(seq->info().image_coordinates, "file");
  for (std::size_t i = 0; i < 3; ++i) {
    const Scan s = seq->readScan(i);
    ASSERT_EQ(s.size(), 64u * 2048u);  // organized: every pixel keeps its slot
    EXPECT_EQ(s.stamp_ns, scans[i].stamp_ns);
    EXPECT_TRUE(s.pose.isApprox(scans[i].pose, 1e-6));
    EXPECT_EQ(s.countReturns(), scans[i].size());
    const std::size_t k = static_cast<std::size_t>(scans[i].ring[17]) * 2048 + scans[i].column[17];
    EXPECT_NEAR((s.xyz[k] - scans[i].xyz[17]).norm(), 0.0, 1e-5);
    EXPECT_EQ(s.ring[k], scans[i].ring[17]);
    EXPECT_EQ(s.column[k], scans[i].column[17]);
    EXPECT_NEAR(s.time[k], scans[i].time[17], 1e-7);
  }
  EXPECT_FALSE(seq->readLabels(1));
  const auto labels = seq->readLabels(2);
  ASSERT_TRUE(labels);
  const std::size_t k = static_cast<std::size_t>(scans[2].ring[17]) * 2048 + scans[2].column[17];
  EXPECT_EQ(label::classOf((*labels)[k]), label::kMoving);
  std::size_t moving = 0;
  for (Label l : *labels) moving += label::isMoving(l);
  EXPECT_EQ(moving, 2u);
}

TEST(DoalsBag, UnknownTopicsAreListedInTheError) {
  test::TempDir tmp;
  const fs::path bag_path = tmp / "other.bag";
  {
    rosbag::Bag bag(bag_path.string(), rosbag::bagmode::Write);
    tf2_msgs::TFMessage tf;
    bag.write("/tf", ros::Time(1, 0), tf);
    sensor_msgs::PointCloud2 a, b;
    bag.write("/velodyne_points", ros::Time(1, 0), a);
    bag.write("/other_points", ros::Time(1, 0), b);
  }
  try {
    openSequence(bag_path.string());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/os1_cloud_node/points"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/velodyne_points (sensor_msgs/PointCloud2)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/tf (tf2_msgs/TFMessage)"), std::string::npos) << msg;
  }
}

TEST(DoalsBag, NotABagIsAClearError) {
  test::TempDir tmp;
  test::writeText(tmp / "broken.bag", "#ROSBAG V2.0\ngarbage");
  EXPECT_THROW(openSequence((tmp / "broken.bag").string()), Error);
}

TEST(DoalsBag, TruncatedCloudIsAnError) {
  sensor_msgs::PointCloud2 msg =
      io::encodeOusterCloud(ousterScan(0, 0.0), SensorModel::os1_64(), "os1_lidar");
  msg.data.resize(msg.data.size() / 2);
  EXPECT_THROW(io::decodePointCloud2(msg, "t.bag (cloud 0)"), Error);
}

TEST(TransformTree, ComposesAChainAndInterpolatesMovingEdges) {
  io::TransformTree tree;
  tree.add("map", "odom", 0, poseFromXyzRpy(10, 0, 0, 0, 0, 0), true);
  tree.add("odom", "base", 0, poseFromXyzRpy(0, 0, 0, 0, 0, 0), false);
  tree.add("odom", "base", 200, poseFromXyzRpy(2, 0, 0, 0, 0, 0), false);
  tree.add("base", "os1_lidar", 0, poseFromXyzRpy(0, 0, 1, 0, 0, 0), true);
  const auto p = tree.lookup("map", "os1_lidar", 100);
  ASSERT_TRUE(p);
  EXPECT_NEAR((p->translation() - Eigen::Vector3d(11, 0, 1)).norm(), 0.0, 1e-12);
  const Trajectory t = tree.trajectory("map", "os1_lidar");
  EXPECT_EQ(t.size(), 2u);
  EXPECT_THROW(tree.trajectory("map", "camera"), Error);
}

}  // namespace
}  // namespace dynalabel
