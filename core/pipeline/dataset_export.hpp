#pragma once
// Export of a curated dataset from a project: the chosen label set of every sequence, only the
// accepted scans if asked, labels outside a range interval cleared, in the SemanticKITTI layout,
// as DOALS indices.csv files, or as PCD files with a label field; plus manifest.json saying what
// went where, which label set (with its provenance) and each scan's review status.
#include <limits>
#include <optional>
#include <string>

#include "core/jobs/job.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

enum class Format { SemanticKitti, Doals, Pcd };
enum class Split { None, LeaveOneLocationOut, Sequence };
Format parseFormat(const std::string& name);
Split parseSplit(const std::string& name);
std::string toString(Format format);
std::string toString(Split split);

struct ExportOptions {
  std::string out_dir;
  Format format = Format::SemanticKitti;
  std::optional<std::int64_t>
      label_set;  ///< one set; default per sequence: newest manual, else newest auto
  bool only_accepted = false;
  Split split = Split::None;
  double min_range_m = 0.0;  ///< labels of points outside become 0 (unlabeled)
  double max_range_m = std::numeric_limits<double>::infinity();
  bool force = false;  ///< replace a non-empty output folder
};

struct ExportSummary {
  std::size_t sequences = 0;
  std::size_t scans = 0;
  std::string manifest;
};

/// Writes into a temporary folder beside `out_dir` and moves it into place at the end, so a
/// failed or cancelled export leaves nothing half-written. Refuses a non-empty `out_dir`
/// unless `force`.
ExportSummary exportDataset(store::Project& project, const ExportOptions& options,
                            const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
