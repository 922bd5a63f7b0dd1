#pragma once
// Evaluating one label set of a project against another (`eval --project`, the GUI's IoU
// review): the metrics are stored in the project with the protocol they were counted under.
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/jobs/job.hpp"

namespace dynalabel {
class Sequence;
}
namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

/// Throws Error when the sets belong to different sequences or share no labelled scan.
evaluation::SequenceMetrics evaluateSets(store::Project& project, std::int64_t predicted,
                                         std::int64_t truth, const evaluation::EvalOptions& options,
                                         const jobs::JobContext& context = {});

/// Keeps a set's stored metrics true while it is edited: re-evaluates a few scans against every
/// set it has metrics for, under the protocol each was stored with, and recounts the pooled
/// summary. Only the edited scans are read; the ground truth's travelling objects (when the
/// protocol asks for them) are found once per truth set and kept.
class MetricsRefresher {
 public:
  /// Returns the truth sets whose metrics were updated.
  std::vector<std::int64_t> refresh(store::Project& project, const Sequence& sequence,
                                    std::int64_t predicted, const std::vector<std::size_t>& scans);

 private:
  std::map<std::pair<std::int64_t, double>, std::set<Label>> travelled_;
};

}  // namespace dynalabel::pipeline
