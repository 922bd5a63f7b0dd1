#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/evaluation/segmentation_metrics.hpp"
#include "core/evaluation/travelled_objects.hpp"

namespace dynalabel::evaluation {
namespace {

Scan line(std::vector<float> ranges) {
  Scan s;
  s.resize(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) s.xyz[i] = {ranges[i], 0, 0};
  return s;
}

TEST(SegmentationMetrics, CountsTheConfusionInsideTheRangeInterval) {
  const Scan s = line({1, 2, 3, 4, 5, 30, 0.2f, 6});
  const Label M = label::make(251), S = label::make(9), P = label::make(label::kPerson),
              U = label::make(0);
  const Labels truth{M, M, S, S, P, M, M, U};
  const Labels pred{M, S, M, S, M, S, S, M};
  const ScanMetrics m = evaluateScan(s, pred, truth, EvalOptions{}, 3);
  // In range 0.5..20 and labelled: points 0..4. tp = {0}, fn = {1}, fp = {2, 4 (person)}, tn = {3}.
  EXPECT_EQ(m.confusion.tp, 1u);
  EXPECT_EQ(m.confusion.fn, 1u);
  EXPECT_EQ(m.confusion.fp, 2u);
  EXPECT_EQ(m.confusion.tn, 1u);
  EXPECT_EQ(m.evaluated_points, 5u);
  EXPECT_DOUBLE_EQ(m.confusion.iou(), 0.25);
  EXPECT_DOUBLE_EQ(m.confusion.precision(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.confusion.recall(), 0.5);
  EvalOptions persons;
  persons.persons_dynamic = true;
  EXPECT_EQ(evaluateScan(s, pred, truth, persons).confusion.tp, 2u);
  EvalOptions far;
  far.max_range_m = 50;
  EXPECT_EQ(evaluateScan(s, pred, truth, far).confusion.fn, 2u);
  EXPECT_THROW(evaluateScan(s, Labels(3), truth, EvalOptions{}), Error);
}

TEST(SegmentationMetrics, RangeBandsSplitTheWindowAtMultiplesOfFiveMetres) {
  const auto doals = rangeBands(EvalOptions{});
  ASSERT_EQ(doals.size(), 4u);
  EXPECT_DOUBLE_EQ(doals[0].from_m, 0.5);
  EXPECT_DOUBLE_EQ(doals[0].to_m, 5.0);
  EXPECT_DOUBLE_EQ(doals[1].from_m, 5.0);
  EXPECT_DOUBLE_EQ(doals[3].from_m, 15.0);
  EXPECT_DOUBLE_EQ(doals[3].to_m, 20.0);
  EvalOptions kitti;
  kitti.min_range_m = 0.0;
  kitti.max_range_m = 50.0;
  EXPECT_EQ(rangeBands(kitti).size(), 10u);
  EvalOptions odd;  // edges that are no multiples of the band width
  odd.min_range_m = 7.0;
  odd.max_range_m = 12.5;
  const auto two = rangeBands(odd);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0].to_m, 10.0);
  EXPECT_DOUBLE_EQ(two[1].to_m, 12.5);
  EvalOptions far;  // the last band takes all beyond the first kMaxRangeBands - 1
  far.max_range_m = 1000.0;
  const auto capped = rangeBands(far);
  ASSERT_EQ(capped.size(), kMaxRangeBands);
  EXPECT_DOUBLE_EQ(capped.back().from_m, 75.0);
  EXPECT_DOUBLE_EQ(capped.back().to_m, 1000.0);
  EvalOptions empty;
  empty.max_range_m = 0.5;
  EXPECT_TRUE(rangeBands(empty).empty());
}

TEST(SegmentationMetrics, EachCountedPointFallsInTheBandOfItsRangeAndTheBandsPoolOverScans) {
  const Scan s = line({1, 4.9f, 5, 12, 19.9f, 20, 0.2f, 30});
  const Label M = label::make(251), S = label::make(9);
  const Labels truth{M, M, S, M, M, S, M, M};
  const Labels pred{M, S, M, M, S, M, M, M};
  const ScanMetrics m = evaluateScan(s, pred, truth, EvalOptions{});
  ASSERT_EQ(m.by_range.size(), 4u);
  // 0.5-5: tp 1 m, fn 4.9 m; 5-10: fp 5 m; 10-15: tp 12 m; 15-20: fn 19.9 m, fp 20 m (closed).
  EXPECT_EQ(m.by_range[0].confusion.tp, 1u);
  EXPECT_EQ(m.by_range[0].confusion.fn, 1u);
  EXPECT_EQ(m.by_range[1].confusion.fp, 1u);
  EXPECT_EQ(m.by_range[1].confusion.tp + m.by_range[1].confusion.fn + m.by_range[1].confusion.tn,
            0u);
  EXPECT_EQ(m.by_range[2].confusion.tp, 1u);
  EXPECT_EQ(m.by_range[3].confusion.fn, 1u);
  EXPECT_EQ(m.by_range[3].confusion.fp, 1u);
  Confusion all;
  for (const auto& b : m.by_range) all += b.confusion;
  EXPECT_EQ(all.tp, m.confusion.tp);
  EXPECT_EQ(all.fp, m.confusion.fp);
  EXPECT_EQ(all.fn, m.confusion.fn);
  const SequenceMetrics two = summarize({m, m});
  ASSERT_EQ(two.pooled_by_range.size(), 4u);
  EXPECT_EQ(two.pooled_by_range[3].confusion.fn, 2u);
  const auto j = toJson(two, EvalOptions{});
  ASSERT_EQ(j["pooled_by_range"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["pooled_by_range"][2]["from_m"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["pooled_by_range"][2]["iou"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["pooled_by_range"][0]["recall"].get<double>(), 0.5);
}

TEST(SegmentationMetrics, LeavesOutUnlabeledPredictionsAndOutliersAndCountsThem) {
  // What the labeller never looked at (beyond its range) is 0: neither static nor moving.
  const Scan s = line({1, 2, 3, 4});
  const Label M = label::make(251), S = label::make(9), U = label::make(0),
              O = label::make(label::kOutlier);
  const ScanMetrics m = evaluateScan(s, {U, U, M, S}, {M, S, M, O}, EvalOptions{});
  EXPECT_EQ(m.confusion.tp, 1u);
  EXPECT_EQ(m.confusion.fn + m.confusion.fp + m.confusion.tn, 0u);
  EXPECT_EQ(m.unlabeled_predictions, 2u);
  EXPECT_EQ(m.unlabeled_moving, 1u);
  EXPECT_EQ(summarize({m, m}).unlabeled_predictions, 4u);
}

TEST(SegmentationMetrics, OnlyObjectsThatTravelCountWhenAsked) {
  // Two moving objects over three scans of a sensor that itself moves 1 m a scan: A travels
  // 1.5 m in the world, B stays put (it only seems to move in the sensor frame).
  std::vector<Scan> scans;
  std::vector<Labels> truth;
  const Label A = label::make(252, 1), B = label::make(254, 2), S = label::make(9);
  for (int i = 0; i < 3; ++i) {
    Scan scan = line({5, 6, 7});
    scan.stamp_ns = 100'000'000LL * i;
    scan.pose.translation() = Eigen::Vector3d(i, 0, 0);
    scan.xyz[0] = Eigen::Vector3f(5.0f - 0.25f * static_cast<float>(i), 0, 0);  // A: +0.75 m/scan
    scan.xyz[1] = Eigen::Vector3f(6.0f - static_cast<float>(i), 1, 0);          // B: still
    scans.push_back(scan);
    truth.push_back({A, B, S});
  }
  const InMemorySequence seq(SensorModel::os1_64(), scans, truth);
  const auto lookup = [&](std::size_t i) { return seq.readLabels(i); };
  const auto travelled = objectsThatTravel(seq, lookup, 1.0);
  EXPECT_EQ(travelled, (std::set<Label>{A}));
  EvalOptions options;
  options.min_travel_m = 1.0;
  const ScanMetrics m = evaluateScan(seq.readScan(0), {S, S, S}, truth[0], options, 0, &travelled);
  EXPECT_EQ(m.confusion.fn, 1u);  // A missed; B left out
  EXPECT_EQ(m.slow_moving, 1u);
  EXPECT_EQ(objectsThatTravel(seq, lookup, 0.1).size(), 1u);
}

TEST(SegmentationMetrics, EmptyDenominatorsCountAsOneAndSummariesFollowBothProtocols) {
  Confusion none;
  EXPECT_DOUBLE_EQ(none.iou(), 1.0);
  EXPECT_DOUBLE_EQ(none.precision(), 1.0);
  ScanMetrics a, b;
  a.confusion = {3, 1, 0, 10};  // iou 0.75
  b.confusion = {1, 0, 3, 10};  // iou 0.25
  const auto m = summarize({a, b});
  EXPECT_DOUBLE_EQ(m.iou.mean, 0.5);
  EXPECT_DOUBLE_EQ(m.iou.std, 0.25);
  EXPECT_DOUBLE_EQ(m.pooled.iou(), 4.0 / 8.0);
  EXPECT_DOUBLE_EQ(m.recall.mean, (1.0 + 0.25) / 2);
  const auto j = toJson(m, EvalOptions{});
  for (const char* key :
       {"mean_iou", "std_iou", "pooled_iou", "mean_precision", "mean_recall", "scans"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scans"].size(), 2u);
}

}  // namespace
}  // namespace dynalabel::evaluation
