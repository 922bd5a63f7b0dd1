// PCD files: our reader and writer against PCL's own (the reference implementation).
#include <filesystem>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/pcd.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using test::TempDir;

struct OusterPoint {
  PCL_ADD_POINT4D;
  float intensity;
  std::uint32_t t;
  std::uint16_t ring;
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
} EIGEN_ALIGN16;

}  // namespace
}  // namespace dynalabel

POINT_CLOUD_REGISTER_POINT_STRUCT(dynalabel::OusterPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(
                                      float, intensity, intensity)(std::uint32_t, t,
                                                                   t)(std::uint16_t, ring, ring))

namespace dynalabel {
namespace {

pcl::PointCloud<OusterPoint> organizedCloud() {
  pcl::PointCloud<OusterPoint> cloud(2048, 64);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 2048; ++c) {
      OusterPoint& p = cloud.at(c, r);
      const double az = 3.14159265 - 6.2831853 * (c + 0.5) / 2048.0;
      p.x = static_cast<float>(5.0 * std::cos(az));
      p.y = static_cast<float>(5.0 * std::sin(az));
      p.z = static_cast<float>(1.0 - r * 0.03);
      p.intensity = static_cast<float>(r + c);
      p.t = static_cast<std::uint32_t>(c * 48828);
      p.ring = static_cast<std::uint16_t>(r);
    }
  cloud.at(7, 3).x = std::numeric_limits<float>::quiet_NaN();  // no return
  return cloud;
}

class PcdFromPcl : public ::testing::TestWithParam<int> {};

TEST_P(PcdFromPcl, ReadsWhatPclWrites) {
  TempDir tmp;
  const auto cloud = organizedCloud();
  const fs::path file = tmp / "scan.pcd";
  pcl::PCDWriter writer;
  if (GetParam() == 0) writer.writeASCII(file.string(), cloud);
  if (GetParam() == 1) writer.writeBinary(file.string(), cloud);
  if (GetParam() == 2) writer.writeBinaryCompressed(file.string(), cloud);
  const auto bytes = readBinaryFile(file);
  io::PcdCloud read = io::parsePcd(bytes.data(), bytes.size(), file.string(), 0);
  EXPECT_EQ(read.width, 2048u);
  EXPECT_EQ(read.height, 64u);
  ASSERT_EQ(read.points.scan.size(), 64u * 2048u);
  EXPECT_TRUE(read.points.has_ring);
  EXPECT_TRUE(read.points.has_time);
  EXPECT_EQ(read.points.non_finite, 1u);
  const Scan& s = read.points.scan;
  const std::size_t k = 10 * 2048 + 99;
  EXPECT_NEAR(s.xyz[k].x(), cloud.at(99, 10).x, 1e-4);
  EXPECT_NEAR(s.intensity[k], 109.0f, 1e-3);
  EXPECT_EQ(s.ring[k], 10);
  EXPECT_NEAR(s.time[k], 99 * 48828e-9, 1e-9);
  EXPECT_FALSE(s.hasReturn(3 * 2048 + 7));
  // Columns come from the per-point time (exact for Ouster).
  io::completeImageCoordinates(read.points, SensorModel::os1_64(), read.height, read.width);
  EXPECT_EQ(read.points.scan.column[k], 99);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdFromPcl, ::testing::Values(0, 1, 2));

TEST(Pcd, PclReadsWhatWeWrite) {
  TempDir tmp;
  Scan s = test::makeTestScan(300, 4);
  Labels labels(s.size(), label::make(251, 2));
  for (auto encoding : {io::PcdEncoding::Ascii, io::PcdEncoding::Binary}) {
    const fs::path file = tmp / "ours.pcd";
    test::writeBytes(file, io::encodePcd(s, &labels, encoding));
    pcl::PointCloud<pcl::PointXYZI> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(file.string(), cloud), 0);
    ASSERT_EQ(cloud.size(), s.size());
    EXPECT_NEAR(cloud[17].x, s.xyz[17].x(), 1e-5);
    EXPECT_NEAR(cloud[17].intensity, s.intensity[17], 1e-3);
    // And we read our own file back, labels included.
    const auto bytes = readBinaryFile(file);
    const auto back = io::parsePcd(bytes.data(), bytes.size(), file.string(), 0);
    EXPECT_EQ(back.points.labels, labels);
    EXPECT_EQ(back.points.scan.ring[17], s.ring[17]);
  }
}

TEST(Pcd, BadFilesGiveClearErrors) {
  auto message = [](const std::string& text) {
    try {
      io::parsePcd(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "bad.pcd", 0);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS "
      "3\n";
  EXPECT_NE(message(header + "DATA ascii\n1 2 3\n4 5 6\n").find("truncated"), std::string::npos);
  EXPECT_NE(message(header + "DATA binary\n12345678").find("truncated"), std::string::npos);
  EXPECT_NE(message(header + "DATA ascii\n1 2 x\n").find("bad.pcd:10: invalid value"),
            std::string::npos);
  EXPECT_NE(message("FIELDS x y\nSIZE 4\n").find("no DATA line"), std::string::npos);
  EXPECT_NE(
      message("VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n")
          .find("x, y and z"),
      std::string::npos);
}

TEST(PcdDirectory, OpensASequenceWithTumPoses) {
  TempDir tmp;
  const std::int64_t t0 = 1'600'000'000'000'000'000LL;  // stamps in ns, as drivers name files
  Trajectory traj({{t0, poseFromXyzRpy(0, 0, 0, 0, 0, 0)},
                   {t0 + 200'000'000, poseFromXyzRpy(2, 0, 0, 0, 0, 0.2)}});
  io::writeTrajectory((tmp / "trajectory.tum").string(), traj, io::TrajectoryFormat::Tum);
  for (int i = 0; i < 3; ++i) {
    Scan s = test::makeTestScan(100, static_cast<std::uint64_t>(i));
    test::writeBytes(tmp / (std::to_string(t0 + i * 100'000'000) + ".pcd"),
                     io::encodePcd(s, nullptr, io::PcdEncoding::Binary));
  }
  const auto seq = openSequence(tmp.path().string());
  EXPECT_EQ(seq->info().format, "pcd");
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_EQ(seq->stamp(1), t0 + 100'000'000);
  EXPECT_NEAR(seq->readScan(1).pose.translation().x(), 1.0, 1e-6);
  EXPECT_EQ(seq->readScan(2).size(), 100u);
}

}  // namespace
}  // namespace dynalabel
