#pragma once
// A whole project's review at a glance (the GUI's overview dock, `dynalabel-cli report`): for
// every sequence and label set, the stored IoU against the sequence's ground truth, the review
// progress and the scans still to look at.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/evaluation/segmentation_metrics.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

struct OverviewRow {
  std::int64_t sequence_id = 0;
  std::string sequence;  ///< its location, else its path
  std::size_t scans = 0;
  std::int64_t set_id = 0;
  std::string set_name, set_kind;
  std::int64_t truth_set_id = 0;  ///< 0: no metrics against a ground truth stored
  std::optional<double> mean_iou, pooled_iou, pooled_precision, pooled_recall;
  std::vector<std::pair<std::size_t, double>> iou_per_scan;
  /// Counts by distance from the sensor (empty where the metrics were stored without them).
  std::vector<evaluation::RangeBandConfusion> pooled_by_range;
  /// Reviews are per sequence: the same counts on every row of a sequence.
  std::size_t accepted = 0, rejected = 0, in_review = 0, to_do = 0;
  /// Scans not accepted yet, worst IoU first (every scan not accepted when there are no metrics).
  std::vector<std::size_t> to_look_at;
};

/// One row per label set that is not a ground truth, sequence by sequence.
std::vector<OverviewRow> projectOverview(store::Project& project);

/// Each band's recall, "0.5-5 m 0.480" (one decimal where the bound needs it), joined by `sep`.
std::string recallByRange(const std::vector<evaluation::RangeBandConfusion>& bands,
                          const char* sep);

/// The table as Markdown (for papers and issue threads) and as CSV (for spreadsheets); at most
/// `scans_listed` scans to look at per row.
std::string overviewMarkdown(const std::vector<OverviewRow>& rows, std::size_t scans_listed = 5);
std::string overviewCsv(const std::vector<OverviewRow>& rows);

}  // namespace dynalabel::pipeline
