// The real KITTI scans of ../shared/data: read exactly, rings recovered, poses in the LiDAR frame.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>
#include <nanoflann.hpp>

#include "core/scan/deskew.hpp"
#include "core/scan/range_image.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;

class KittiReal : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::kittiSequence();
    DYNALABEL_NEED_SHARED_DATA(dir_);
    sequence_ = openSequence(dir_.string());
  }
  fs::path dir_;
  std::unique_ptr<Sequence> sequence_;
};

TEST_F(KittiReal, ReadsEveryScanWithItsExactPointCount) {
  const SequenceInfo& info = sequence_->info();
  EXPECT_EQ(info.format, "semantic-kitti");
  EXPECT_EQ(info.sensor, "hdl-64");
  ASSERT_EQ(info.scans, 6u);
  EXPECT_EQ(info.labelled_scans, 3u);
  EXPECT_TRUE(info.has_poses);
  for (std::size_t i = 0; i < info.scans; ++i) {
    const auto bytes = fs::file_size(
        dir_ / "velodyne" /
        (std::string(6 - std::to_string(i).size(), '0') + std::to_string(i) + ".bin"));
    const Scan scan = sequence_->readScan(i);
    EXPECT_EQ(scan.size(), bytes / 16);
    EXPECT_TRUE(scan.consistent());
    EXPECT_EQ(sequence_->hasLabels(i), i < 3);
  }
}

TEST_F(KittiReal, LabelsMatchTheirScansAndHoldOneMovingMotorcyclist) {
  for (std::size_t i = 0; i < 3; ++i) {
    const Scan scan = sequence_->readScan(i);
    const auto labels = sequence_->readLabels(i);
    ASSERT_TRUE(labels);
    ASSERT_EQ(labels->size(), scan.size());
    std::size_t moving = 0, cars = 0;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (std::size_t k = 0; k < labels->size(); ++k) {
      if (label::classOf((*labels)[k]) == 255) {
        ++moving;
        centre += scan.xyz[k];
      }
      cars += label::classOf((*labels)[k]) == 10 ? 1 : 0;
    }
    EXPECT_GE(moving, 70u);
    EXPECT_LE(moving, 90u);
    EXPECT_GT(cars, 1000u);
    centre /= static_cast<float>(moving);
    EXPECT_NEAR(centre.head<2>().norm(), 24.0, 3.0);  // about 24 m ahead
  }
  EXPECT_FALSE(sequence_->readLabels(4).has_value());
}

TEST_F(KittiReal, RecoversAllSixtyFourRingsFromTheScanOrder) {
  EXPECT_EQ(sequence_->info().image_coordinates, "scan order");
  const Scan scan = sequence_->readScan(0);
  std::vector<double> sum(64, 0.0);
  std::vector<int> count(64, 0);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    ASSERT_LT(scan.ring[i], 64);
    sum[scan.ring[i]] += std::asin(scan.xyz[i].z() / scan.xyz[i].norm());
    ++count[scan.ring[i]];
  }
  for (int r = 1; r < 64; ++r) {
    ASSERT_GT(count[r], 500) << r;
    EXPECT_LT(sum[r] / count[r], sum[r - 1] / count[r - 1])
        << "ring " << r << " is not below ring " << r - 1;
  }
  const RangeImage image = RangeImage::fromScan(scan, 64, 2048);
  // A ring of up to ~2150 points in 2048 columns loses a few to collisions, no more.
  EXPECT_LT(static_cast<double>(image.collisions()) / scan.size(), 0.06);
  std::size_t isolated_holes = 0;
  for (int r = 0; r < 64; ++r)
    for (int c = 1; c + 1 < 2048; ++c)
      isolated_holes += image.empty(r, c) && !image.empty(r, c - 1) && !image.empty(r, c + 1);
  EXPECT_LT(static_cast<double>(isolated_holes) / image.filledPixels(), 0.01);
}

/// Median range jump between consecutive points of a ring where the azimuth wraps behind the car:
/// the sweep's seam, where its first and last points meet 0.1 s (0.86 m of driving) apart.
double rearSeamJump(const Scan& s) {
  std::vector<double> jumps;
  for (std::size_t k = 1; k < s.size(); ++k) {
    if (s.ring[k] != s.ring[k - 1]) continue;
    const double y0 = std::atan2(s.xyz[k - 1].y(), s.xyz[k - 1].x()),
                 y1 = std::atan2(s.xyz[k].y(), s.xyz[k].x());
    if (y0 > 2.5 && y1 < -2.5) jumps.push_back(std::abs(s.xyz[k].norm() - s.xyz[k - 1].norm()));
  }
  std::nth_element(jumps.begin(), jumps.begin() + jumps.size() / 2, jumps.end());
  return jumps[jumps.size() / 2];
}

TEST_F(KittiReal, DeskewingClosesTheSweepSeam) {
  double raw = 0.0, deskewed = 0.0;
  for (std::size_t i = 1; i < 5; ++i) {
    Scan s = sequence_->readScan(i);
    raw += rearSeamJump(s) / 4.0;
    deskew(s, sequence_->trajectory());
    deskewed += rearSeamJump(s) / 4.0;
  }
  std::cout << "median range jump at the sweep seam: raw " << raw << " m, deskewed " << deskewed
            << " m\n";
  EXPECT_GT(raw, 0.5);
  EXPECT_LT(deskewed, 0.3 * raw);
}

struct Cloud {
  std::vector<Eigen::Vector3f> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};

TEST_F(KittiReal, PosesAreLidarPosesThatAlignTheScans) {
  // The data's own check: scan 5 aligned to scan 0 with the poses brings the 90th percentile
  // nearest-neighbour distance down to 0.66 m (1.2 m with identity poses, measured this way).
  auto worldPoints = [&](std::size_t i) {
    Scan s = sequence_->readScan(i);
    deskew(s, sequence_->trajectory());
    Cloud c;
    for (std::size_t k = 0; k < s.size(); ++k)
      c.pts.push_back((s.pose * s.xyz[k].cast<double>()).cast<float>());
    return c;
  };
  const Cloud reference = worldPoints(0);
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3>;
  Tree tree(3, reference, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  auto p90 = [&](const std::vector<Eigen::Vector3f>& pts) {
    std::vector<float> d;
    for (std::size_t k = 0; k < pts.size(); k += 7) {
      std::size_t idx;
      float dist2;
      nanoflann::KNNResultSet<float> result(1);
      result.init(&idx, &dist2);
      tree.findNeighbors(result, pts[k].data(), nanoflann::SearchParams());
      d.push_back(std::sqrt(dist2));
    }
    std::nth_element(d.begin(), d.begin() + d.size() * 9 / 10, d.end());
    return d[d.size() * 9 / 10];
  };
  Scan raw5 = sequence_->readScan(5);
  std::vector<Eigen::Vector3f> identity(raw5.xyz.begin(), raw5.xyz.end());
  const float before = p90(identity);
  const float after = p90(worldPoints(5).pts);
  std::cout << "p90 nearest-neighbour distance: identity " << before << " m, with poses " << after
            << " m\n";
  EXPECT_GT(before, 1.0f);
  EXPECT_LT(after, 0.75f);
  EXPECT_LT(after, 0.7f * before);
  // LiDAR x points forward: the car drives about 4.3 m along +x in 5 scans.
  const Eigen::Vector3d t5 = sequence_->readScan(5).pose.translation();
  EXPECT_GT(t5.x(), 4.0);
  EXPECT_LT(std::abs(t5.y()), 0.5);
}

}  // namespace
}  // namespace dynalabel
