#include "core/evaluation/segmentation_metrics.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace dynalabel::evaluation {
namespace {

Summary summaryOf(const std::vector<double>& values) {
  Summary s;
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(values.size()));
  return s;
}

/// The index in rangeBands(options) of a point `range` m away, inside the window.
std::size_t rangeBandOf(double range, const EvalOptions& options, std::size_t bands) {
  const double first = std::floor(options.min_range_m / kRangeBandWidthM);
  const double k = std::floor(range / kRangeBandWidthM) - first;
  return k <= 0.0 ? 0 : std::min(static_cast<std::size_t>(k), bands - 1);
}

}  // namespace

std::vector<RangeBand> rangeBands(const EvalOptions& options) {
  std::vector<RangeBand> bands;
  double from = std::max(options.min_range_m, 0.0);
  while (from < options.max_range_m) {
    double to = (std::floor(from / kRangeBandWidthM) + 1.0) * kRangeBandWidthM;
    if (to >= options.max_range_m || bands.size() + 1 == kMaxRangeBands) to = options.max_range_m;
    bands.push_back({from, to});
    from = to;
  }
  return bands;
}

PointTruth pointTruth(const Scan& scan, std::size_t i, const Labels& truth,
                      const EvalOptions& options, const std::set<Label>* travelled) {
  const std::uint16_t gt_class = label::classOf(truth[i]);
  if (gt_class == label::kUnlabeled || gt_class == label::kOutlier) return PointTruth::LeftOut;
  const float r2 = scan.xyz[i].squaredNorm();
  if (r2 < static_cast<float>(options.min_range_m * options.min_range_m) ||
      r2 > static_cast<float>(options.max_range_m * options.max_range_m))
    return PointTruth::LeftOut;
  const bool gt =
      label::isMovingClass(gt_class) || (options.persons_dynamic && gt_class == label::kPerson);
  if (gt && travelled && label::isMovingClass(gt_class) && !travelled->count(truth[i]))
    return PointTruth::SlowMoving;
  return gt ? PointTruth::Moving : PointTruth::Static;
}

ScanMetrics evaluateScan(const Scan& scan, const Labels& predicted, const Labels& truth,
                         const EvalOptions& options, std::size_t index,
                         const std::set<Label>* travelled) {
  if (predicted.size() != scan.size() || truth.size() != scan.size())
    fail("scan " + std::to_string(index) + ": " + std::to_string(predicted.size()) +
         " predicted and " + std::to_string(truth.size()) + " true labels for " +
         std::to_string(scan.size()) + " points");
  ScanMetrics m;
  m.scan = index;
  for (const RangeBand& band : rangeBands(options)) m.by_range.push_back({band, {}});
  const std::size_t bands = m.by_range.size();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const PointTruth t = pointTruth(scan, i, truth, options, travelled);
    if (t == PointTruth::LeftOut) continue;
    if (t == PointTruth::SlowMoving) {
      ++m.slow_moving;
      continue;
    }
    const bool gt = t == PointTruth::Moving;
    if (label::classOf(predicted[i]) == label::kUnlabeled) {
      ++m.unlabeled_predictions;
      m.unlabeled_moving += gt ? 1 : 0;
      continue;
    }
    const bool pred = label::isMoving(predicted[i]);
    ++m.evaluated_points;
    m.confusion.add(pred, gt);
    if (bands > 0)
      m.by_range[rangeBandOf(scan.xyz[i].norm(), options, bands)].confusion.add(pred, gt);
  }
  return m;
}

SequenceMetrics summarize(std::vector<ScanMetrics> scans) {
  SequenceMetrics m;
  std::vector<double> iou, precision, recall;
  for (const auto& s : scans) {
    m.pooled += s.confusion;
    if (m.pooled_by_range.empty())  // every scan of a sequence has the same bands
      for (const auto& b : s.by_range) m.pooled_by_range.push_back({b.band, {}});
    for (std::size_t k = 0; k < std::min(s.by_range.size(), m.pooled_by_range.size()); ++k)
      m.pooled_by_range[k].confusion += s.by_range[k].confusion;
    m.unlabeled_predictions += s.unlabeled_predictions;
    m.unlabeled_moving += s.unlabeled_moving;
    m.slow_moving += s.slow_moving;
    iou.push_back(s.confusion.iou());
    precision.push_back(s.confusion.precision());
    recall.push_back(s.confusion.recall());
  }
  m.iou = summaryOf(iou);
  m.precision = summaryOf(precision);
  m.recall = summaryOf(recall);
  m.scans = std::move(scans);
  return m;
}

nlohmann::json protocolJson(const EvalOptions& options) {
  return {{"min_range_m", options.min_range_m},
          {"max_range_m", options.max_range_m},
          {"persons_dynamic", options.persons_dynamic},
          {"min_travel_m", options.min_travel_m}};
}

EvalOptions protocolOptions(const nlohmann::json& protocol) {
  EvalOptions o;
  o.min_range_m = protocol.value("min_range_m", o.min_range_m);
  o.max_range_m = protocol.value("max_range_m", o.max_range_m);
  o.persons_dynamic = protocol.value("persons_dynamic", o.persons_dynamic);
  o.min_travel_m = protocol.value("min_travel_m", o.min_travel_m);
  return o;
}

nlohmann::json toJson(const std::vector<RangeBandConfusion>& bands) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [band, c] : bands)
    out.push_back({{"from_m", band.from_m},
                   {"to_m", band.to_m},
                   {"iou", c.iou()},
                   {"precision", c.precision()},
                   {"recall", c.recall()},
                   {"tp", c.tp},
                   {"fp", c.fp},
                   {"fn", c.fn},
                   {"tn", c.tn}});
  return out;
}

nlohmann::json toJson(const SequenceMetrics& m, const EvalOptions& options, bool per_scan) {
  nlohmann::json j = {
      {"protocol", protocolJson(options)},
      {"scans_evaluated", m.scans.size()},
      {"mean_iou", m.iou.mean},
      {"std_iou", m.iou.std},
      {"mean_precision", m.precision.mean},
      {"std_precision", m.precision.std},
      {"mean_recall", m.recall.mean},
      {"std_recall", m.recall.std},
      {"pooled_iou", m.pooled.iou()},
      {"pooled_precision", m.pooled.precision()},
      {"pooled_recall", m.pooled.recall()},
      {"pooled",
       {{"tp", m.pooled.tp}, {"fp", m.pooled.fp}, {"fn", m.pooled.fn}, {"tn", m.pooled.tn}}},
      {"unlabeled_predictions", m.unlabeled_predictions},
      {"unlabeled_moving", m.unlabeled_moving},
      {"slow_moving_left_out", m.slow_moving}};
  j["pooled_by_range"] = toJson(m.pooled_by_range);
  if (per_scan) {
    nlohmann::json scans = nlohmann::json::array();
    for (const auto& s : m.scans)
      scans.push_back({{"scan", s.scan},
                       {"iou", s.confusion.iou()},
                       {"precision", s.confusion.precision()},
                       {"recall", s.confusion.recall()},
                       {"tp", s.confusion.tp},
                       {"fp", s.confusion.fp},
                       {"fn", s.confusion.fn},
                       {"points", s.evaluated_points},
                       {"unlabeled_predictions", s.unlabeled_predictions}});
    j["scans"] = scans;
  }
  return j;
}

}  // namespace dynalabel::evaluation
