#include "ui/jobs/gui_jobs.hpp"

#include <QCoreApplication>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/learning/inference.hpp"
#include "core/occupancy/labeler.hpp"
#include "core/odometry/project_odometry.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"
#include "ui/demo.hpp"

namespace dynalabel::ui {

JobRunner::Work labelerJob(const QString& project_path, std::int64_t sequence_id,
                           const occupancy::LabelerConfig& config) {
  return [project_path, sequence_id, config](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto sequence = openSequence(project.sequence(sequence_id).path);
    occupancy::Labeler labeler(*sequence, config);
    const nlohmann::json params = {{"labeler", labeler.config().toJson()}, {"complete", false}};
    const auto set = project.createLabelSet(sequence_id, store::LabelSetKind::Auto, "auto",
                                            "dynalabel", params.dump());
    const auto job = project.createJob(
        "label", nlohmann::json({{"sequence_id", sequence_id}, {"label_set_id", set}}).dump());
    project.updateJob(job, "running", 0.0, "");
    try {
      const auto stats = labeler.run(context, [&](occupancy::LabeledScan&& s) {
        project.storeLabels(set, s.index, s.labels);
        project.storeFlags(set, s.index, s.flags);
      });
      project.updateLabelSetParams(set,
                                   nlohmann::json({{"labeler", labeler.config().toJson()},
                                                   {"complete", true},
                                                   {"seconds_per_scan", stats.seconds_per_scan}})
                                       .dump());
      project.updateJob(job, "done", 1.0, "");
      return QCoreApplication::translate("Jobs", "label set %1: %2 moving objects, %3 s per scan")
          .arg(set)
          .arg(stats.dynamic_objects)
          .arg(stats.seconds_per_scan, 0, 'f', 3);
    } catch (const Cancelled&) {
      project.updateJob(job, "cancelled", 0.0, "");
      throw;
    } catch (const std::exception& e) {
      project.updateJob(job, "failed", 0.0, "", e.what());
      throw;
    }
  };
}

JobRunner::Work evaluationJob(const QString& project_path, std::int64_t pred, std::int64_t truth,
                              const evaluation::EvalOptions& options) {
  return [project_path, pred, truth, options](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto p = project.labelSet(pred), t = project.labelSet(truth);
    if (p.sequence_id != t.sequence_id) fail("the two label sets belong to different sequences");
    const auto sequence = openSequence(project.sequence(p.sequence_id).path);
    std::vector<evaluation::ScanMetrics> scans;
    for (std::size_t i = 0; i < sequence->size(); ++i) {
      context.throwIfCancelled();
      const auto a = project.loadLabels(pred, i), b = project.loadLabels(truth, i);
      if (a && b)
        scans.push_back(evaluation::evaluateScan(sequence->readScan(i), *a, *b, options, i));
      context.report("evaluate", i + 1, sequence->size());
    }
    if (scans.empty()) fail("no scan has labels in both sets");
    const auto m = evaluation::summarize(std::move(scans));
    project.storeMetrics(pred, truth, m, evaluation::toJson(m, options, false)["protocol"].dump());
    return QCoreApplication::translate("Jobs", "mean IoU %1, pooled IoU %2")
        .arg(m.iou.mean, 0, 'f', 3)
        .arg(m.pooled.iou(), 0, 'f', 3);
  };
}

JobRunner::Work exportJob(const QString& project_path, const exporter::ExportOptions& options) {
  return [project_path, options](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto summary = exporter::exportDataset(project, options, context);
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
    const auto job = project.createJob("train", config.toJson().dump());
    project.updateJob(job, "running", 0.0, "");
    try {
      const auto report = learning::trainModel(project, train_sets, val_sets, config,
                                               model_path.toStdString(), context);
      project.updateJob(job, "done", 1.0, "");
      const double iou = report.epochs.empty() ? 0.0 : report.epochs.back().val_iou;
      return QCoreApplication::translate("Jobs", "model %1: validation IoU %2 after %3 epochs")
          .arg(model_path)
          .arg(iou, 0, 'f', 3)
          .arg(report.epochs.size());
    } catch (const Cancelled&) {
      project.updateJob(job, "cancelled", 0.0, "");
      throw;
    } catch (const std::exception& e) {
      project.updateJob(job, "failed", 0.0, "", e.what());
      throw;
    }
  };
}

JobRunner::Work inferenceJob(const QString& project_path, std::int64_t sequence_id,
                             const QString& model_path, const learning::PredictorOptions& options) {
  return [=](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto report = learning::inferSequence(project, sequence_id, model_path.toStdString(),
                                                options, "dynalabel", context);
    return QCoreApplication::translate("Jobs", "label set %1: 3D-MiniNet, %2 s per scan")
        .arg(report.label_set_id)
        .arg(report.network_seconds_per_scan, 0, 'f', 3);
  };
}

JobRunner::Work odometryJob(const QString& project_path, std::int64_t sequence_id,
                            std::optional<std::int64_t> label_set, int deskew_passes,
                            std::shared_ptr<OdometryMaps> maps) {
  return [=](const jobs::JobContext& context) {
    store::Project project(project_path.toStdString(), store::Project::Mode::Open);
    const auto sequence = openSequence(project.sequence(sequence_id).path);
    std::optional<store::LabelSetRecord> set;
    if (label_set) set = project.labelSet(*label_set);
    odometry::OdometryOptions options;
    options.keep_map = !set;
    options.deskew_passes = deskew_passes;
    const auto standard = odometry::runOdometry(*sequence, {}, options, context);
    maps->trajectory_ids.push_back(
        odometry::storeOdometryRun(project, sequence_id, standard, std::nullopt));
    const odometry::OdometryRun* shown = &standard;
    odometry::OdometryRun aware;
    if (set) {
      options.keep_map = true;
      aware = odometry::runOdometry(*sequence, odometry::labelSetLookup(project, set->id), options,
                                    context);
      maps->trajectory_ids.push_back(odometry::storeOdometryRun(project, sequence_id, aware, set));
      shown = &aware;
    }
    maps->map_points = shown->map_points;
    maps->discarded_points = shown->discarded_points;
    return QCoreApplication::translate("Jobs", "LOAM: %1 ms per scan, %2 of the features dynamic")
        .arg(1e3 * shown->odometrySecondsPerScan(), 0, 'f', 1)
        .arg(QString::number(
                 100.0 * odometry::toJson(*shown)["discarded_feature_fraction"].get<double>(), 'f',
                 1) +
             "%");
  };
}

JobRunner::Work demoJob(const QString& folder) {
  return [folder](const jobs::JobContext& context) { return createDemoProject(folder, context); };
}

}  // namespace dynalabel::ui
