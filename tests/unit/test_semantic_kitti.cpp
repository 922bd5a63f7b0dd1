// SemanticKITTI layout: writer/reader round trip and every bad-input case.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/parallel.hpp"
#include "core/io/kitti_files.hpp"
#include "core/io/semantic_kitti.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using test::TempDir;

/// Writes a 3-scan sequence with labels on scans 0 and 2.
fs::path writeSequence(const TempDir& tmp, std::vector<Scan>& scans) {
  const fs::path dir = tmp / "sequences" / "07";
  io::SemanticKittiWriter writer(dir, "os1-64", {});
  for (std::size_t i = 0; i < 3; ++i) {
    Scan s = test::makeTestScan(500 + i, i);
    s.pose =
        poseFromXyzRpy(static_cast<double>(i), 0.5, 0.0, 0.01, 0.02, 0.1 * static_cast<double>(i));
    Labels labels(s.size());
    for (std::size_t k = 0; k < labels.size(); ++k)
      labels[k] = label::make(k % 3 ? 9 : 251, static_cast<std::uint16_t>(k % 5));
    writer.writeScan(i, s, i == 1 ? nullptr : &labels);
    scans.push_back(s);
  }
  writer.finish();
  return dir;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SemanticKitti, RoundTripKeepsPointsLabelsPosesTimesAndImageCoordinates) {
  TempDir tmp;
  std::vector<Scan> scans;
  writeSequence(tmp, scans);
  const auto seq = openSequence(tmp.path().string());  // dataset root with one sequence
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_EQ(seq->info().sensor, "os1-64");
  EXPECT_EQ(seq->info().labelled_scans, 2u);
  EXPECT_EQ(seq->info().image_coordinates, "file");
  for (std::size_t i = 0; i < 3; ++i) {
    const Scan s = seq->readScan(i);
    ASSERT_EQ(s.size(), scans[i].size());
    EXPECT_EQ(s.stamp_ns, scans[i].stamp_ns);
    EXPECT_TRUE(s.pose.isApprox(scans[i].pose, 1e-7));
    for (std::size_t k = 0; k < s.size(); ++k) {
      EXPECT_EQ(s.xyz[k], scans[i].xyz[k]);
      EXPECT_EQ(s.intensity[k], scans[i].intensity[k]);
      EXPECT_EQ(s.ring[k], scans[i].ring[k]);
      EXPECT_EQ(s.column[k], scans[i].column[k]);
      EXPECT_EQ(s.time[k], scans[i].time[k]);
    }
    EXPECT_EQ(seq->hasLabels(i), i != 1);
  }
  const auto labels = seq->readLabels(2);
  ASSERT_TRUE(labels);
  EXPECT_EQ((*labels)[3], label::make(251, 3));
}

// The simulator writes the scans of a batch from its worker threads at once.
TEST(SemanticKitti, ScansWrittenFromSeveralThreadsAtOnceKeepEveryPoseInOrder) {
  TempDir tmp;
  const fs::path dir = tmp / "sequences" / "00";
  constexpr std::size_t kScans = 600;
  {
    io::SemanticKittiWriter writer(dir, "os1-64", {});
    parallelFor(kScans, 4, [&](std::size_t i) {
      Scan s = test::makeTestScan(2, i);
      s.pose = poseFromXyzRpy(static_cast<double>(i), 0.0, 0.0, 0.0, 0.0, 0.0);
      writer.writeScan(i, s, nullptr);
    });
    writer.finish();
  }
  const auto seq = openSequence(dir.string());
  ASSERT_EQ(seq->size(), kScans);
  for (std::size_t i = 0; i < kScans; ++i)
    ASSERT_DOUBLE_EQ(seq->readScan(i).pose.translation().x(), static_cast<double>(i)) << i;
}

TEST(SemanticKitti, TruncatedScanNamesFileAndOffset) {
  TempDir tmp;
  std::vector<Scan> scans;
  const fs::path dir = writeSequence(tmp, scans);
  const fs::path bin = dir / "velodyne" / "000001.bin";
  fs::resize_file(bin, fs::file_size(bin) - 5);
  const auto seq = openSequence(dir.string());
  const std::string msg = messageOf([&] { seq->readScan(1); });
  EXPECT_NE(msg.find("000001.bin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("byte"), std::string::npos) << msg;
}

TEST(SemanticKitti, LabelCountMismatchIsAnError) {
  TempDir tmp;
  std::vector<Scan> scans;
  const fs::path dir = writeSequence(tmp, scans);
  fs::resize_file(dir / "labels" / "000000.label", 4 * 10);
  const auto seq = openSequence(dir.string());
  const std::string msg = messageOf([&] { seq->readLabels(0); });
  EXPECT_NE(msg.find("000000.label"), std::string::npos) << msg;
  EXPECT_NE(msg.find("10 labels for a scan of 500 points"), std::string::npos) << msg;
}

TEST(SemanticKitti, NonFinitePointIsAnErrorWithItsOffset) {
  Scan s = test::makeTestScan(4, 1);
  s.xyz[2].y() = std::numeric_limits<float>::quiet_NaN();
  const auto bytes = io::encodeVelodyneBin(s);
  const std::string msg =
      messageOf([&] { io::parseVelodyneBin(bytes.data(), bytes.size(), "x.bin"); });
  EXPECT_NE(msg.find("x.bin: at byte 32: point 2 is not finite"), std::string::npos) << msg;
}

TEST(SemanticKitti, MalformedPosesLineNamesTheLine) {
  const std::string text = "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n";
  const std::string msg = messageOf([&] { io::parseKittiPoses(text, "poses.txt"); });
  EXPECT_NE(msg.find("poses.txt:2:"), std::string::npos) << msg;
  const std::string not_rotation = "2 0 0 0 0 1 0 0 0 0 1 0\n";
  EXPECT_NE(messageOf([&] { io::parseKittiPoses(not_rotation, "p.txt"); }).find("p.txt:1:"),
            std::string::npos);
}

TEST(SemanticKitti, FewerPosesThanScansIsAnError) {
  TempDir tmp;
  std::vector<Scan> scans;
  const fs::path dir = writeSequence(tmp, scans);
  const std::string poses = readTextFile(dir / "poses.txt");
  const auto lines = splitLines(poses);
  test::writeText(dir / "poses.txt", std::string(lines[0]) + "\n" + std::string(lines[1]) + "\n");
  const std::string msg = messageOf([&] { openSequence(dir.string()); });
  EXPECT_NE(msg.find("fewer poses than scans: 2 poses for 3 scans"), std::string::npos) << msg;
}

TEST(SemanticKitti, MalformedTimesAndCalibAreErrors) {
  EXPECT_NE(messageOf([&] { io::parseTimes("0.0\nabc\n", "times.txt"); }).find("times.txt:2:"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { io::parseTimes("0.2\n0.1\n", "times.txt"); }).find("increase"),
            std::string::npos);
  EXPECT_NE(messageOf([&] {
              io::parseKittiCalibTr("P0: 1 2\nTr: 1 2 3\n", "calib.txt");
            }).find("calib.txt:2:"),
            std::string::npos);
  EXPECT_FALSE(io::parseKittiCalibTr("P0: 1 0 0\n", "calib.txt").has_value());
}

TEST(SemanticKitti, CalibrationTurnsCameraPosesIntoLidarPoses) {
  TempDir tmp;
  const fs::path dir = tmp / "seq";
  io::SemanticKittiWriter writer(dir, "hdl-64", {});
  writer.writeScan(0, test::makeTestScan(10, 3), nullptr);
  writer.writeScan(1, test::makeTestScan(10, 4), nullptr);
  writer.finish();
  // Camera frame: z forward, x right, y down. Tr maps LiDAR (x fwd, y left, z up) to camera.
  Pose tr = Pose::Identity();
  tr.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  test::writeText(dir / "calib.txt", io::formatKittiCalib(tr));
  Pose cam1 = Pose::Identity();
  cam1.translation() = Eigen::Vector3d(0, 0, 2.0);  // 2 m forward in camera coordinates
  test::writeText(dir / "poses.txt", io::formatKittiPoses({Pose::Identity(), cam1}));
  const auto seq = openSequence(dir.string());
  EXPECT_NEAR((seq->readScan(1).pose.translation() - Eigen::Vector3d(2, 0, 0)).norm(), 0.0, 1e-9);
}

TEST(SemanticKitti, NotASequenceIsAClearError) {
  TempDir tmp;
  EXPECT_NE(messageOf([&] { openSequence(tmp.path().string()); }).find("not a supported sequence"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { openSequence((tmp / "missing").string()); }).find("no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace dynalabel
