#pragma once
// Moving-object segmentation metrics: IoU, precision and recall of the moving class per scan,
// summarised by two protocols — DOALS (points 0.5-20 m from the sensor, mean and standard
// deviation of per-scan values, a metric with a zero denominator counts as 1) and
// SemanticKITTI-MOS (one confusion matrix pooled over all scans).
#include <cstdint>
#include <set>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::evaluation {

struct EvalOptions {
  double min_range_m = 0.5;
  double max_range_m = 20.0;
  bool persons_dynamic = false;  ///< count ground-truth class 30 (standing person) as dynamic
  /// > 0: moving objects whose centroid travels less than this within the sequence are left out
  /// (see objectsThatTravel); 0 scores every moving point.
  double min_travel_m = 0.0;
};

struct Confusion {
  std::uint64_t tp = 0, fp = 0, fn = 0, tn = 0;
  Confusion& operator+=(const Confusion& o) {
    tp += o.tp, fp += o.fp, fn += o.fn, tn += o.tn;
    return *this;
  }
  /// Counts one point, called moving or not, against whether it moves.
  void add(bool predicted_moving, bool truly_moving) {
    if (predicted_moving)
      ++(truly_moving ? tp : fp);
    else
      ++(truly_moving ? fn : tn);
  }
  /// Ratios with a zero denominator are 1 (nothing to find and nothing wrongly found).
  double iou() const { return ratio(tp, tp + fp + fn); }
  double precision() const { return ratio(tp, tp + fp); }
  double recall() const { return ratio(tp, tp + fn); }
  static double ratio(std::uint64_t num, std::uint64_t den) {
    return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
  }
};

/// Points are also counted by their distance from the sensor, in bands this wide, so a review
/// shows whether what is missed or wrongly found lies near the sensor or far from it.
inline constexpr double kRangeBandWidthM = 5.0;
/// At most this many bands; the last one reaches to the window's end, however far.
inline constexpr std::size_t kMaxRangeBands = 16;

struct RangeBand {
  double from_m = 0.0, to_m = 0.0;  ///< [from, to), the last one closed
};

/// The bands that split the range window of `options` at multiples of kRangeBandWidthM:
/// 0.5-5, 5-10, 10-15 and 15-20 m for DOALS; none for an empty window.
std::vector<RangeBand> rangeBands(const EvalOptions& options);

/// The points of one range band, counted.
struct RangeBandConfusion {
  RangeBand band;
  Confusion confusion;
};

struct ScanMetrics {
  std::size_t scan = 0;
  Confusion confusion;
  std::vector<RangeBandConfusion> by_range;  ///< one per band of rangeBands(options)
  std::size_t evaluated_points = 0;
  /// Left out because the prediction is unlabeled (0): outside the labeller's range, say.
  std::size_t unlabeled_predictions = 0;
  std::size_t unlabeled_moving = 0;  ///< of those, moving in the ground truth
  std::size_t slow_moving = 0;       ///< left out: moving objects that travel too little
};

struct Summary {
  double mean = 0.0, std = 0.0;
};

struct SequenceMetrics {
  std::vector<ScanMetrics> scans;
  Summary iou, precision, recall;                   ///< DOALS: over scans
  Confusion pooled;                                 ///< SemanticKITTI-MOS: over all points
  std::vector<RangeBandConfusion> pooled_by_range;  ///< over all points, per range band
  std::size_t unlabeled_predictions = 0, unlabeled_moving = 0, slow_moving = 0;  ///< left out
};

/// How the protocol counts point i's ground truth: left out (unlabeled or outlier class, outside
/// the range interval), left out as an object that travels too little (`travelled` given and
/// the object not in it), or static or moving.
enum class PointTruth : std::uint8_t { LeftOut, SlowMoving, Static, Moving };
PointTruth pointTruth(const Scan& scan, std::size_t i, const Labels& truth,
                      const EvalOptions& options, const std::set<Label>* travelled = nullptr);

/// Compares predicted with ground-truth labels of one scan. Points whose ground truth is
/// unlabeled (class 0) or an outlier (1), whose prediction is unlabeled (0), or outside the range
/// interval are left out; unlabeled predictions are counted. Throws Error on a size mismatch.
/// With `travelled` (the objects that travel far enough), other moving points are left out.
ScanMetrics evaluateScan(const Scan& scan, const Labels& predicted, const Labels& truth,
                         const EvalOptions& options, std::size_t index = 0,
                         const std::set<Label>* travelled = nullptr);

SequenceMetrics summarize(std::vector<ScanMetrics> scans);

/// Each band's counts and IoU, precision and recall (`pooled_by_range` of eval's report).
nlohmann::json toJson(const std::vector<RangeBandConfusion>& bands);
nlohmann::json toJson(const SequenceMetrics& m, const EvalOptions& options, bool per_scan = true);
/// The protocol as stored beside metrics, and back (missing fields keep their defaults).
nlohmann::json protocolJson(const EvalOptions& options);
EvalOptions protocolOptions(const nlohmann::json& protocol);

}  // namespace dynalabel::evaluation
