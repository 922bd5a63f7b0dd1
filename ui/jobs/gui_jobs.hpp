#pragma once
// The long-running work the GUI starts, as JobRunner work functions. Each opens its own
// project connection (SQLite connections are per thread) and records itself in the jobs table.
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QString>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/learning/trainer.hpp"
#include "core/occupancy/labeler_config.hpp"
#include "core/pipeline/dataset_export.hpp"
#include "core/pipeline/infer_sequence.hpp"
#include "ui/jobs/job_runner.hpp"

namespace dynalabel::ui {

/// Runs the automatic labeler on a sequence of the project into a new 'auto' label set.
JobRunner::Work labelerJob(const QString& project, std::int64_t sequence_id,
                           const occupancy::LabelerConfig& config);
/// Computes and stores IoU/precision/recall of `pred` against `truth`.
JobRunner::Work evaluationJob(const QString& project, std::int64_t pred, std::int64_t truth,
                              const evaluation::EvalOptions& options);
JobRunner::Work exportJob(const QString& project, const pipeline::ExportOptions& options);
/// Trains 3D-MiniNet on label sets of the project and registers the model.
JobRunner::Work trainJob(const QString& project, std::vector<std::int64_t> train_sets,
                         std::vector<std::int64_t> val_sets, const learning::TrainConfig& config,
                         const QString& model_path);
/// Runs a trained model on a sequence into a new 'model' label set.
JobRunner::Work inferenceJob(const QString& project, std::int64_t sequence_id,
                             const QString& model_path, const pipeline::InferenceOptions& options);

/// What the LOAM comparison leaves for the views: the map of the last run (dynamic-aware when
/// it ran) and the dynamic points it left out, in the world frame.
struct OdometryMaps {
  std::vector<Eigen::Vector3f> map_points, discarded_points;
  std::vector<std::int64_t> trajectory_ids;
};
/// Standard LOAM and, given a label set, dynamic-aware LOAM with it; both stored. See
/// odometry::OdometryOptions::deskew_passes for `deskew_passes`.
JobRunner::Work odometryJob(const QString& project, std::int64_t sequence_id,
                            std::optional<std::int64_t> label_set, int deskew_passes,
                            std::shared_ptr<OdometryMaps> maps);
/// Simulates the demo sequence and creates its project (see demo.hpp).
JobRunner::Work demoJob(const QString& folder);

}  // namespace dynalabel::ui
