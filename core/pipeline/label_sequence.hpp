#pragma once
// Labelling a sequence, the user action behind `dynalabel-cli label` and the GUI's labeller job:
// the labeller runs, each scan's labels go to the project (a new 'auto' set, its job row saying
// how the run ended) and to whoever else wants them (label files), and the run's report is one
// value for both front ends.
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/jobs/job.hpp"
#include "core/occupancy/labeler.hpp"

namespace dynalabel {
class Sequence;
}
namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

/// Where labels go besides the caller's own sink: a project, or nowhere.
struct LabelTarget {
  store::Project* project = nullptr;  ///< not owned; null: no project
  std::int64_t sequence_id = 0;       ///< the sequence's id in `project`
  std::string author;                 ///< stored with the label set
};

struct LabelOutcome {
  occupancy::LabelerStats stats;
  occupancy::LabelerConfig config;  ///< as the labeller resolved it (range chosen, ...)
  std::int64_t label_set_id = 0;    ///< 0 without a project
  std::int64_t job_id = 0;
};

using LabeledScanSink = std::function<void(const occupancy::LabeledScan&)>;

/// Runs the labeller over `sequence`. With a project, a new 'auto' label set holds every labelled
/// scan as it is emitted; a failure or cancellation leaves those scans stored and says so in the
/// job row. Rethrows what the labeller threw.
LabelOutcome labelSequence(const Sequence& sequence, const occupancy::LabelerConfig& config,
                           const LabelTarget& target, const jobs::JobContext& context,
                           const LabeledScanSink& each_scan = {});

/// The run's report (labeler.json): figures, notes, why the range is what it is, every parameter.
nlohmann::json labelReport(const Sequence& sequence, const LabelOutcome& outcome);

}  // namespace dynalabel::pipeline
