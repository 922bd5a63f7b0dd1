#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/scan/label_table.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/range_image.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel {
namespace {

TEST(Labels, PackClassAndInstanceLikeSemanticKitti) {
  const Label l = label::make(251, 7);
  EXPECT_EQ(label::classOf(l), 251);
  EXPECT_EQ(label::instanceOf(l), 7);
  EXPECT_EQ(l, (7u << 16) | 251u);
  EXPECT_TRUE(label::isMoving(l));
  EXPECT_FALSE(label::isMoving(label::make(label::kPerson)));
  EXPECT_TRUE(label::isMovingClass(259));
  EXPECT_FALSE(label::isMovingClass(260));
}

TEST(LabelTable, BuiltinHasTheSemanticKittiAndMosClasses) {
  const LabelTable& t = LabelTable::builtin();
  ASSERT_NE(t.find(0), nullptr);
  EXPECT_EQ(t.find(9)->name, "static");
  EXPECT_EQ(t.find(30)->name, "person");
  EXPECT_EQ(t.find(10)->name, "car");
  for (std::uint16_t id = 251; id <= 259; ++id) {
    ASSERT_NE(t.find(id), nullptr) << id;
    EXPECT_TRUE(t.find(id)->moving);
  }
  EXPECT_EQ(t.findByName("moving-person")->id, 254);
  // SemanticKITTI's car colour is BGR (245, 150, 100): RGB here.
  EXPECT_EQ(t.color(10), (std::array<std::uint8_t, 3>{100, 150, 245}));
}

TEST(LabelTable, RejectsAMovingFlagOutsideTheMovingIds) {
  EXPECT_THROW(LabelTable::fromYaml(
                   "classes:\n  - {id: 10, name: car, color: [1,2,3], moving: true}\n", "t.yaml"),
               Error);
  EXPECT_THROW(LabelTable::fromYaml("classes: [", "t.yaml"), Error);
}

TEST(SensorModel, ColumnsRunClockwiseFromTheBackAndInvertAzimuth) {
  const SensorModel& s = SensorModel::os1_64();
  EXPECT_EQ(s.rings, 64);
  EXPECT_EQ(s.columns, 2048);
  EXPECT_NEAR(s.elevation_rad.front() - s.elevation_rad.back(), 33.2 * M_PI / 180.0, 1e-9);
  for (int c : {0, 1, 511, 1024, 2047}) EXPECT_EQ(s.columnOfAzimuth(s.azimuthOfColumn(c)), c);
  EXPECT_EQ(s.columnOfAzimuth(0.0), 1024);  // forward is mid-sweep
  EXPECT_LT(s.azimuthOfColumn(100), s.azimuthOfColumn(99));
  for (int r : {0, 17, 63})
    EXPECT_EQ(s.nearestRing(s.elevation_rad[static_cast<std::size_t>(r)] + 1e-4), r);
  EXPECT_EQ(s.nearestRing(1.0), 0);
  EXPECT_EQ(s.nearestRing(-1.0), 63);
}

/// The ring nearest to `elevation` by a binary search over the elevations (top first).
int nearestRingBySearch(const SensorModel& s, double elevation) {
  const auto it = std::lower_bound(s.elevation_rad.begin(), s.elevation_rad.end(), elevation,
                                   [](double a, double b) { return a > b; });
  if (it == s.elevation_rad.begin()) return 0;
  if (it == s.elevation_rad.end()) return s.rings - 1;
  const auto hi = static_cast<std::size_t>(it - s.elevation_rad.begin());
  return static_cast<int>(
      s.elevation_rad[hi - 1] - elevation < elevation - s.elevation_rad[hi] ? hi - 1 : hi);
}

TEST(SensorModel, TheNearestRingIsTheOneABinarySearchFindsForEvenAndUnevenBeams) {
  // A sensor whose beams bunch near the horizon, as KITTI's HDL-64 and real elevation tables do.
  SensorModel uneven = SensorModel::hdl_64();
  for (std::size_t r = 0; r < uneven.elevation_rad.size(); ++r) {
    const double t = static_cast<double>(r) / (uneven.elevation_rad.size() - 1);
    uneven.elevation_rad[r] = (3.0 - 27.0 * t * t * t) * M_PI / 180.0;
  }
  std::mt19937 rng(5);
  for (const SensorModel* s :
       {&SensorModel::os1_64(), &SensorModel::hdl_64(), static_cast<const SensorModel*>(&uneven)}) {
    const double top = s->elevation_rad.front(), bottom = s->elevation_rad.back();
    std::uniform_real_distribution<double> elevation(bottom - 0.2, top + 0.2);
    for (int k = 0; k < 20000; ++k) {
      const double e = elevation(rng);
      ASSERT_EQ(s->nearestRing(e), nearestRingBySearch(*s, e)) << s->name << " at " << e;
    }
    for (std::size_t r = 0; r + 1 < s->elevation_rad.size(); ++r) {  // on and between the beams
      const double on = s->elevation_rad[r], mid = 0.5 * (on + s->elevation_rad[r + 1]);
      EXPECT_EQ(s->nearestRing(on), static_cast<int>(r)) << s->name;
      EXPECT_EQ(s->nearestRing(mid), nearestRingBySearch(*s, mid)) << s->name;
    }
  }
  EXPECT_EQ(SensorModel::os1_64().nearestRing(std::nan("")), 0);
}

TEST(SensorModel, APointFallsInThePixelOfTheBeamThatMeasuredIt) {
  for (const SensorModel* sensor : {&SensorModel::os1_64(), &SensorModel::hdl_64()})
    for (const int ring : {0, 31, sensor->rings - 1})
      for (const int column : {0, 700, sensor->columns - 1}) {
        const Eigen::Vector3f p = (12.0 * sensor->beamDirection(ring, column)).cast<float>();
        EXPECT_EQ(sensor->pixelOf(p), ring * sensor->columns + column)
            << sensor->name << " ring " << ring << " column " << column;
      }
  EXPECT_EQ(SensorModel::os1_64().pixelOf(Eigen::Vector3f::Zero()), -1);  // no return
}

TEST(SensorModel, KittiTimesAreRelativeToMidSweep) {
  const SensorModel& s = SensorModel::hdl_64();
  EXPECT_NEAR(s.timeOfAzimuth(0.0), 0.0, 1e-9);  // facing forward at the stamp
  // The HDL-64 turns counter-clockwise: the sweep starts behind the car on its right side.
  EXPECT_NEAR(s.timeOfAzimuth(-M_PI + 1e-9), -0.05, 1e-6);
  EXPECT_NEAR(s.timeOfAzimuth(M_PI - 1e-9), 0.05, 1e-6);
  EXPECT_LT(s.timeOfAzimuth(-0.1), s.timeOfAzimuth(0.1));
  EXPECT_GT(SensorModel::os1_64().timeOfAzimuth(-0.1), SensorModel::os1_64().timeOfAzimuth(0.1));
}

TEST(RangeImage, KeepsTheClosestPointPerPixelAndCountsCollisions) {
  Scan scan;
  scan.resize(3);
  scan.xyz[0] = {5, 0, 0};
  scan.xyz[1] = {3, 0, 0};
  scan.xyz[2] = {0, 0, 0};  // no return: not placed
  for (std::size_t i = 0; i < 3; ++i) {
    scan.ring[i] = 2;
    scan.column[i] = 10;
  }
  const RangeImage image = RangeImage::fromScan(scan, 4, 16);
  EXPECT_EQ(image.index(2, 10), 1);
  EXPECT_FLOAT_EQ(image.range(2, 10), 3.0f);
  EXPECT_EQ(image.collisions(), 1u);
  EXPECT_EQ(image.filledPixels(), 1u);
  EXPECT_TRUE(image.empty(0, 0));
  EXPECT_EQ(image.wrapColumn(-1), 15);
}

}  // namespace
}  // namespace dynalabel

namespace dynalabel {
namespace {

std::vector<std::int64_t> stampsEvery100ms(std::size_t n) {
  std::vector<std::int64_t> stamps;
  for (std::size_t i = 0; i < n; ++i) stamps.push_back(static_cast<std::int64_t>(i) * 100'000'000);
  return stamps;
}

Trajectory onePosePerStamp(const std::vector<std::int64_t>& stamps) {
  std::vector<StampedPose> poses;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    Pose p = Pose::Identity();
    p.translation().x() = static_cast<double>(i);  // 10 m/s
    poses.push_back({stamps[i], p});
  }
  return Trajectory(std::move(poses));
}

std::string name(std::size_t i) {
  return "scan-" + std::to_string(i);
}

TEST(SweepCoverage, OusterSweepsStartAtTheStampSoTheLastOneIsExtendedOnce) {
  const auto stamps = stampsEvery100ms(5);
  std::vector<std::string> notes;
  const Trajectory t =
      coverSweeps(onePosePerStamp(stamps), stamps, SensorModel::os1_64(), name, notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("0.100 s after the last pose"), std::string::npos) << notes[0];
  EXPECT_EQ(notes[0].find("before"), std::string::npos) << notes[0];
  // The last sweep ends 0.1 s after the last pose, 1 m farther on at 10 m/s.
  ASSERT_TRUE(t.at(500'000'000));
  EXPECT_NEAR(t.at(500'000'000)->translation().x(), 5.0, 1e-9);
  EXPECT_FALSE(t.at(-1));
}

TEST(SweepCoverage, KittiSweepsStraddleTheStampSoBothEndsAreExtended) {
  const auto stamps = stampsEvery100ms(5);
  std::vector<std::string> notes;
  const Trajectory t =
      coverSweeps(onePosePerStamp(stamps), stamps, SensorModel::hdl_64(), name, notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("0.050 s before the first pose and 0.050 s after"), std::string::npos)
      << notes[0];
  EXPECT_NEAR(t.at(-50'000'000)->translation().x(), -0.5, 1e-9);
  EXPECT_NEAR(t.at(450'000'000)->translation().x(), 4.5, 1e-9);
}

TEST(SweepCoverage, AScanBeyondOneSweepOfThePosesIsNamed) {
  auto stamps = stampsEvery100ms(5);
  const Trajectory poses = onePosePerStamp(stamps);
  stamps.push_back(900'000'000);  // four sweeps after the last pose
  std::vector<std::string> notes;
  try {
    coverSweeps(poses, stamps, SensorModel::os1_64(), name, notes);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scan scan-5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.900 s to 1.000 s"), std::string::npos) << e.what();
  }
}

TEST(SweepCoverage, ACoveredTrajectoryIsLeftAsItIsWithoutANote) {
  const auto stamps = stampsEvery100ms(5);
  const std::vector<std::int64_t> inner(stamps.begin() + 1, stamps.end() - 2);
  std::vector<std::string> notes;
  const Trajectory t =
      coverSweeps(onePosePerStamp(stamps), inner, SensorModel::os1_64(), name, notes);
  EXPECT_TRUE(notes.empty());
  EXPECT_EQ(t.size(), stamps.size());
}

}  // namespace
}  // namespace dynalabel
