// Range residuals against earlier scans: exact for a static scene seen from two poses, large on
// the people who moved in between, and the sequence helper's edge cases.
#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace dynalabel {
namespace {

struct Crowd {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::LidarSimulator> lidar;
  sim::SimulatedScan scan(std::size_t k) const {
    return lidar->simulate(k, 0.1 * static_cast<double>(k + 1));
  }
};

Crowd crowd(sim::Scenario scenario = sim::Scenario::Crowd, sim::PopulationConfig population = {}) {
  Crowd c;
  c.world = sim::buildTown({scenario, 11, 3.0, population});
  c.lidar =
      std::make_unique<sim::LidarSimulator>(*c.world, SensorModel::os1_64(), sim::LidarNoise{}, 11);
  return c;
}

double fractionAbove(const std::vector<float>& values, float threshold) {
  if (values.empty()) return 0.0;
  const auto n =
      std::count_if(values.begin(), values.end(), [&](float v) { return v > threshold; });
  return static_cast<double>(n) / static_cast<double>(values.size());
}

TEST(RangeResidual, TheSameSceneFromAnotherPoseLeavesNoResidual) {
  const Scan current = crowd(sim::Scenario::Static).scan(4).scan;
  // The same points, described from a sensor 0.8 m aside and turned by 0.3 rad: moved back by
  // the poses they coincide again, so only pixels two points share keep a residual.
  Scan elsewhere = current;
  elsewhere.pose = current.pose * poseFromXyzRpy(0.8, -0.3, 0.1, 0.02, 0.0, 0.3);
  const Eigen::Isometry3f into = (elsewhere.pose.inverse() * current.pose).cast<float>();
  for (auto& p : elsewhere.xyz) p = into * p;
  const std::vector<float> residual =
      rangeResiduals(current, elsewhere, SensorModel::os1_64(), ResidualForm::Span);
  ASSERT_EQ(residual.size(), current.size());
  EXPECT_LT(fractionAbove(residual, 1e-4f), 0.01);
  // Without the poses' motion the same points are far off: the residual sees the sensor move.
  Scan unmoved = elsewhere;
  unmoved.pose = current.pose;
  EXPECT_GT(fractionAbove(
                rangeResiduals(current, unmoved, SensorModel::os1_64(), ResidualForm::Span), 0.05f),
            0.3);
}

TEST(SequenceResiduals, PeopleWhoMovedStandOutOfTheStaticScene) {
  const Crowd c = crowd();
  std::vector<Scan> scans;
  for (std::size_t k = 0; k <= 10; ++k) scans.push_back(c.scan(k).scan);
  const Labels labels = c.scan(10).labels;
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  SequenceResiduals residuals(sequence, {3}, ResidualForm::Span);
  const std::vector<float> residual = residuals.of(10, scans[10]).at(0);
  std::vector<float> moving, still;
  for (std::size_t i = 0; i < residual.size(); ++i)
    (label::isMoving(labels[i]) ? moving : still).push_back(residual[i]);
  ASSERT_GT(moving.size(), 500u);
  for (const float r : residual) ASSERT_TRUE(r >= 0.0f && r <= 1.0f);
  // In 0.3 s a walker moves about 0.4 m, as much as a body is wide: across the beams most of
  // the body leaves its pixels, along them the range changes by a few per cent only. The carried
  // sensor moves, pitches and sways too; the poses and the deskewing by them take that out.
  EXPECT_GT(fractionAbove(moving, 0.1f), 0.3);
  EXPECT_GT(fractionAbove(moving, 0.1f), 8.0 * fractionAbove(still, 0.1f));
  EXPECT_LT(fractionAbove(still, 0.1f), 0.05);
  // Not deskewed, the sway within each sweep is left on the static scene.
  EXPECT_GT(fractionAbove(
                rangeResiduals(scans[10], scans[7], sequence.sensor(), ResidualForm::Span), 0.1f),
            2.0 * fractionAbove(still, 0.1f));
}

TEST(RangeResidual, TheSpanLeavesWallsAlongTheWalkStillAndSlowWalkersMoving) {
  // Walls a metre beside the walk, seen along their length, and people walking slowly by.
  sim::PopulationConfig slow_by_walls;
  slow_by_walls.walls_beside_path = 3;
  slow_by_walls.walker_speed_min_mps = 0.5;
  slow_by_walls.walker_speed_max_mps = 1.0;
  const Crowd c = crowd(sim::Scenario::Crowd, slow_by_walls);
  constexpr std::size_t kScans = 26;
  constexpr int kOffset = 5;  // half a second
  std::vector<Scan> scans;
  std::vector<Labels> labels;
  for (std::size_t k = 0; k < kScans; ++k) {
    sim::SimulatedScan simulated = c.scan(k);
    scans.push_back(std::move(simulated.scan));
    labels.push_back(std::move(simulated.labels));
  }
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  SequenceResiduals pixel(sequence, {kOffset}, ResidualForm::Pixel);
  SequenceResiduals span(sequence, {kOffset}, ResidualForm::Span);
  // Within 6 m of the sensor, where the walls stand and slow walkers move least across the beams.
  std::vector<float> still_pixel, still_span, moving_pixel, moving_span;
  for (std::size_t k = kOffset; k < kScans; k += 4) {
    const std::vector<float> by_pixel = pixel.of(k, scans[k]).at(0);
    const std::vector<float> by_span = span.of(k, scans[k]).at(0);
    for (std::size_t i = 0; i < scans[k].size(); ++i) {
      ASSERT_LE(by_span[i], by_pixel[i]) << "the span holds the pixel's own range";
      if (!scans[k].hasReturn(i) || scans[k].xyz[i].norm() > 6.0f) continue;
      const bool moving = label::isMoving(labels[k][i]);
      (moving ? moving_pixel : still_pixel).push_back(by_pixel[i]);
      (moving ? moving_span : still_span).push_back(by_span[i]);
    }
  }
  ASSERT_GT(moving_pixel.size(), 300u);
  ASSERT_GT(still_pixel.size(), 100000u);
  // A few per cent of the range: what a wall at a grazing angle changes within one pixel, and a
  // walker at 0.5-1 m/s moves in half a second three metres away.
  constexpr float kFewPerCent = 0.02f;
  const double still_by_pixel = fractionAbove(still_pixel, kFewPerCent);
  const double still_by_span = fractionAbove(still_span, kFewPerCent);
  const double moving_by_pixel = fractionAbove(moving_pixel, kFewPerCent);
  const double moving_by_span = fractionAbove(moving_span, kFewPerCent);
  std::printf(
      "within 6 m, above 2 %%: still %.3f by the pixel, %.3f by the span; moving %.3f, "
      "%.3f (%zu still points, %zu moving)\n",
      still_by_pixel, still_by_span, moving_by_pixel, moving_by_span, still_pixel.size(),
      moving_pixel.size());
  // The span takes out most of what the still scene leaves and keeps most of the walkers'.
  EXPECT_LT(still_by_span, 0.25 * still_by_pixel);
  EXPECT_GT(moving_by_span, 0.5 * moving_by_pixel);
}

/// A sequence that knows no poses (as a folder of PCD files without a trajectory).
class WithoutPoses : public InMemorySequence {
 public:
  using InMemorySequence::InMemorySequence;
  const Trajectory& trajectory() const override { return none_; }

 private:
  Trajectory none_;
};

TEST(SequenceResiduals, ComparesWithEarlierScansAndTheFirstWithItself) {
  const Crowd c = crowd();
  std::vector<Scan> scans;
  for (std::size_t k = 0; k < 4; ++k) scans.push_back(c.scan(k).scan);
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  SequenceResiduals residuals(sequence, {1, 2}, ResidualForm::Span);
  const RangeResiduals first = residuals.of(0, scans[0]);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(*std::max_element(first[0].begin(), first[0].end()), 0.0f);
  std::vector<Scan> deskewed = scans;
  for (Scan& s : deskewed) deskew(s, sequence.trajectory());
  const RangeResiduals second = residuals.of(1, scans[1]);  // scan 0 for both offsets
  EXPECT_EQ(second[0],
            rangeResiduals(deskewed[1], deskewed[0], sequence.sensor(), ResidualForm::Span));
  EXPECT_EQ(second[1], second[0]);
  const RangeResiduals last = residuals.of(3, scans[3]);
  EXPECT_EQ(last[0],
            rangeResiduals(deskewed[3], deskewed[2], sequence.sensor(), ResidualForm::Span));
  EXPECT_EQ(last[1],
            rangeResiduals(deskewed[3], deskewed[1], sequence.sensor(), ResidualForm::Span));
  // The scan just compared is kept deskewed, for the fusion after the network to place.
  ASSERT_NE(residuals.deskewedScan(3), nullptr);
  EXPECT_EQ(residuals.deskewedScan(3)->xyz, deskewed[3].xyz);
  EXPECT_EQ(residuals.deskewedScan(0), nullptr) << "no later scan needs it";
  // Out of order (training draws scans spread over a set) gives the same.
  SequenceResiduals fresh(sequence, {1, 2}, ResidualForm::Span);
  EXPECT_EQ(fresh.of(3, scans[3]), last);

  SequenceResiduals none(sequence, {}, ResidualForm::Span);
  EXPECT_TRUE(none.of(2, scans[2]).empty());
  EXPECT_EQ(none.deskewedScan(2), nullptr) << "nothing deskewed without offsets";
  EXPECT_THROW(SequenceResiduals(sequence, {0}, ResidualForm::Span), Error);
  const WithoutPoses unposed(SensorModel::os1_64(), scans);
  EXPECT_NO_THROW(
      SequenceResiduals(unposed, {}, ResidualForm::Span));  // a single-scan model needs none
  try {
    SequenceResiduals(unposed, {1}, ResidualForm::Span);
    ADD_FAILURE() << "residuals without poses";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no poses"), std::string::npos);
  }
}

TEST(SequenceResiduals, BothFormsGiveThePixelsChannelThenTheSpansForEachEarlierScan) {
  const Crowd c = crowd();
  std::vector<Scan> scans;
  for (std::size_t k = 0; k < 6; ++k) scans.push_back(c.scan(k).scan);
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  const std::vector<int> offsets{1, 3};
  const RangeResiduals by_pixel =
      SequenceResiduals(sequence, offsets, ResidualForm::Pixel).of(5, scans[5]);
  const RangeResiduals by_span =
      SequenceResiduals(sequence, offsets, ResidualForm::Span).of(5, scans[5]);
  const RangeResiduals both =
      SequenceResiduals(sequence, offsets, ResidualForm::PixelAndSpan).of(5, scans[5]);
  ASSERT_EQ(both.size(), residualChannels(offsets.size(), ResidualForm::PixelAndSpan));
  ASSERT_EQ(both.size(), 4u);
  EXPECT_EQ(both[0], by_pixel[0]);
  EXPECT_EQ(both[1], by_span[0]);
  EXPECT_EQ(both[2], by_pixel[1]);
  EXPECT_EQ(both[3], by_span[1]);
  EXPECT_NE(both[0], both[1]) << "the span leaves some of the pixel's residuals out";
  // Before the first scan both channels of each offset are 0, as one is by a single form.
  const RangeResiduals first =
      SequenceResiduals(sequence, offsets, ResidualForm::PixelAndSpan).of(0, scans[0]);
  ASSERT_EQ(first.size(), 4u);
  for (const auto& channel : first)
    EXPECT_EQ(*std::max_element(channel.begin(), channel.end()), 0.0f);
  EXPECT_EQ(parseResidualForm("both"), ResidualForm::PixelAndSpan);
  EXPECT_STREQ(toString(ResidualForm::PixelAndSpan), "both");
  EXPECT_EQ(residualChannels(3, ResidualForm::Span), 3u);
}

TEST(ResidualForm, EachFormReadsBackFromItsNameAndHasItsOwnWords) {
  const ResidualForm forms[] = {ResidualForm::Pixel, ResidualForm::Span,
                                ResidualForm::PixelAndSpan};
  std::set<std::string> names, words;
  for (ResidualForm form : forms) {
    EXPECT_EQ(parseResidualForm(toString(form)), form);
    names.insert(toString(form));
    words.insert(describe(form));
  }
  EXPECT_EQ(names.size(), 3u);
  EXPECT_EQ(words.size(), 3u);
  EXPECT_EQ(describe(ResidualForm::PixelAndSpan), "the pixel's and the span's residuals");
  EXPECT_THROW(parseResidualForm("Pixel"), Error);
  EXPECT_THROW(parseResidualForm(""), Error);
}

TEST(SequenceResiduals, PoseNoiseLeavesResidualsOnTheStaticSceneDrawnOncePerScanAndOffset) {
  const Crowd c = crowd(sim::Scenario::Static);
  std::vector<Scan> scans;
  for (std::size_t k = 0; k <= 6; ++k) scans.push_back(c.scan(k).scan);
  const InMemorySequence sequence(SensorModel::os1_64(), scans);
  const RangeResiduals exact =
      SequenceResiduals(sequence, {1, 3}, ResidualForm::Pixel).of(6, scans[6]);
  // No deviation is no noise: the residuals are bit for bit those of the poses as they are.
  EXPECT_EQ(SequenceResiduals(sequence, {1, 3}, ResidualForm::Pixel, {0.0, 0.0, 9}).of(6, scans[6]),
            exact);

  // Far more than a real sequence's poses are off, so the draws stand out of the residuals the
  // simulator's range noise and the reprojection already leave on a static scene.
  const PoseNoise decimetres{0.3, 2.0, 9};
  SequenceResiduals noisy(sequence, {1, 3}, ResidualForm::Pixel, decimetres);
  const RangeResiduals off = noisy.of(6, scans[6]);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_GT(fractionAbove(off[k], 0.1f), 2.0 * fractionAbove(exact[k], 0.1f)) << k;
    EXPECT_GT(fractionAbove(off[k], 0.1f), 0.15) << k;
  }
  // The same seed draws the same errors, in any order the scans are read; each offset its own,
  // and another seed others.
  SequenceResiduals again(sequence, {1, 3}, ResidualForm::Pixel, decimetres);
  again.of(2, scans[2]);
  EXPECT_EQ(again.of(6, scans[6]), off);
  SequenceResiduals one_offset(sequence, {3}, ResidualForm::Pixel, decimetres);
  EXPECT_EQ(one_offset.of(6, scans[6]).at(0), off[1]);
  SequenceResiduals other_seed(sequence, {1, 3}, ResidualForm::Pixel, {0.3, 2.0, 10});
  EXPECT_NE(other_seed.of(6, scans[6]), off);
  EXPECT_THROW(SequenceResiduals(sequence, {1}, ResidualForm::Pixel, {-0.01, 0.0, 1}), Error);
}

}  // namespace
}  // namespace dynalabel
