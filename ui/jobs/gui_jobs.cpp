#include "ui/jobs/gui_jobs.hpp"

#include <QCoreApplication>
#include <QStringList>
#include <nlohmann/json.hpp>

#include "core/pipeline/evaluate_sets.hpp"
#include "core/pipeline/infer_sequence.hpp"
#include "core/pipeline/label_sequence.hpp"
#include "core/pipeline/odometry_in_project.hpp"
#include "core/pipeline/train_model.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"
#include "ui/demo.hpp"
#include "ui/recall_by_distance.hpp"

namespace dynalabel::ui {

JobRunner::Work labelerJob(const QString& project_path, std::int64_t sequence_id,
                           const occupancy::LabelerConfig& config) {
  return [project_path, sequence_id, config](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto sequence = openSequence(project.sequence(sequence_id).path);
    const auto outcome =
        pipeline::labelSequence(*sequence, config, {&project, sequence_id, "dynalabel"}, context);
    return QCoreApplication::translate("Jobs", "label set %1: %2 moving objects, %3 s per scan")
        .arg(outcome.label_set_id)
        .arg(outcome.stats.dynamic_objects)
        .arg(outcome.stats.seconds_per_scan, 0, 'f', 3);
  };
}

JobRunner::Work evaluationJob(const QString& project_path, std::int64_t pred, std::int64_t truth,
                              const evaluation::EvalOptions& options) {
  return [project_path, pred, truth, options](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto m = pipeline::evaluateSets(project, pred, truth, options, context);
    // Recall by distance tells an annotator where the labels miss: near the sensor or far off.
    return QCoreApplication::translate("Jobs", "mean IoU %1, pooled IoU %2; recall by distance: %3")
        .arg(m.iou.mean, 0, 'f', 3)
        .arg(m.pooled.iou(), 0, 'f', 3)
        .arg(recallByDistance(m.pooled_by_range));
  };
}

JobRunner::Work exportJob(const QString& project_path, const pipeline::ExportOptions& options) {
  return [project_path, options](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto summary = pipeline::exportDataset(project, options, context);
    return QCoreApplication::translate("Jobs", "exported %1 scans of %2 sequences")
        .arg(summary.scans)
        .arg(summary.sequences);
  };
}

JobRunner::Work trainJob(const QString& project_path, std::vector<std::int64_t> train_sets,
                         std::vector<std::int64_t> val_sets, const learning::TrainConfig& config,
                         const QString& model_path) {
  return [=](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto report = pipeline::trainFromProject(project, train_sets, val_sets, config,
                                                   model_path.toStdString(), context);
    if (report.epochs.empty() || val_sets.empty())
      return QCoreApplication::translate("Jobs", "model %1: %2 epochs, no validation set")
          .arg(model_path)
          .arg(report.epochs.size());
    // The written model at its threshold, and each validation set alone: one set can carry the
    // pooled figure.
    QString message = QCoreApplication::translate("Jobs",
                                                  "model %1: validation IoU %2 at its threshold %3 "
                                                  "(eval's protocol, %4-%5 m) after %6 epochs")
                          .arg(model_path)
                          .arg(report.threshold_val.iou, 0, 'f', 3)
                          .arg(report.moving_threshold, 0, 'f', 2)
                          .arg(config.val_min_range_m)
                          .arg(config.val_max_range_m)
                          .arg(report.epochs.size());
    if (report.val_set_scores.size() > 1) {
      QStringList sets;
      for (const auto& set : report.val_set_scores)
        sets << QStringLiteral("%1 %2")
                    .arg(QString::fromStdString(set.name))
                    .arg(set.val.iou, 0, 'f', 3);
      message += QCoreApplication::translate("Jobs", "; by validation set: %1")
                     .arg(sets.join(QStringLiteral(", ")));
    }
    return message;
  };
}

JobRunner::Work inferenceJob(const QString& project_path, std::int64_t sequence_id,
                             const QString& model_path, const pipeline::InferenceOptions& options) {
  return [=](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto report = pipeline::inferSequence(project, sequence_id, model_path.toStdString(),
                                                options, "dynalabel", context);
    const char* done = report.poses_refined
                           ? QT_TRANSLATE_NOOP("Jobs",
                                               "label set %1: 3D-MiniNet, %2 s per scan, scans "
                                               "compared along their poses refined by ICP")
                           : QT_TRANSLATE_NOOP("Jobs", "label set %1: 3D-MiniNet, %2 s per scan");
    return QCoreApplication::translate("Jobs", done)
        .arg(report.label_set_id)
        .arg(report.network_seconds_per_scan, 0, 'f', 3);
  };
}

JobRunner::Work odometryJob(const QString& project_path, std::int64_t sequence_id,
                            std::optional<std::int64_t> label_set, int deskew_passes,
                            std::shared_ptr<OdometryMaps> maps) {
  return [=](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    odometry::OdometryOptions options;
    options.deskew_passes = deskew_passes;
    const auto runs = pipeline::compareOdometry(project, sequence_id, label_set, options, context);
    for (const auto& r : runs) maps->trajectory_ids.push_back(r.trajectory_id);
    const odometry::OdometryRun& shown = runs.back().run;
    maps->map_points = shown.map_points;
    maps->discarded_points = shown.discarded_points;
    return QCoreApplication::translate("Jobs", "LOAM: %1 ms per scan, %2 of the features dynamic")
        .arg(1e3 * shown.odometrySecondsPerScan(), 0, 'f', 1)
        .arg(QString::number(
                 100.0 * odometry::toJson(shown)["discarded_feature_fraction"].get<double>(), 'f',
                 1) +
             "%");
  };
}

JobRunner::Work demoJob(const QString& folder) {
  return [folder](const jobs::JobContext& context) { return createDemoProject(folder, context); };
}

}  // namespace dynalabel::ui
