#pragma once
// The long-running work the GUI starts, as JobRunner work functions. Each opens its own
// project connection (SQLite connections are per thread) and records itself in the jobs table.
#include <QString>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/export/dataset_export.hpp"
#include "core/occupancy/labeler_config.hpp"
#include "ui/jobs/job_runner.hpp"

namespace dynalabel::ui {

/// Runs the automatic labeler on a sequence of the project into a new 'auto' label set.
JobRunner::Work labelerJob(const QString& project, std::int64_t sequence_id,
                           const occupancy::LabelerConfig& config);
/// Computes and stores IoU/precision/recall of `pred` against `truth`.
JobRunner::Work evaluationJob(const QString& project, std::int64_t pred, std::int64_t truth,
                              const evaluation::EvalOptions& options);
JobRunner::Work exportJob(const QString& project, const exporter::ExportOptions& options);
/// Simulates the demo sequence and creates its project (see demo.hpp).
JobRunner::Work demoJob(const QString& folder);

}  // namespace dynalabel::ui
