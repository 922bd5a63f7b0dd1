#pragma once
// Evaluating one label set of a project against another (`eval --project`, the GUI's IoU
// review): the metrics are stored in the project with the protocol they were counted under.
#include <cstdint>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/jobs/job.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

/// Throws Error when the sets belong to different sequences or share no labelled scan.
evaluation::SequenceMetrics evaluateSets(store::Project& project, std::int64_t predicted,
                                         std::int64_t truth, const evaluation::EvalOptions& options,
                                         const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
