// The main window's background work: the labeller, the IoU review, training, inference, the
// LOAM comparison, export and the demo, each started as a job through the pipeline (gui_jobs),
// with what the window shows when it ends.
#include <filesystem>

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QStatusBar>

#include "core/common/error.hpp"
#include "core/learning/starter_model.hpp"
#include "core/scan/sequence.hpp"
#include "ui/app_settings.hpp"
#include "ui/demo.hpp"
#include "ui/dialogs/export_dialog.hpp"
#include "ui/dialogs/train_dialog.hpp"
#include "ui/jobs/gui_jobs.hpp"
#include "ui/jobs/job_runner.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/overview_dock.hpp"
#include "ui/panels/review_dock.hpp"
#include "ui/panels/trajectory_dock.hpp"
#include "ui/session/project_session.hpp"
#include "ui/views/point_cloud_view.hpp"

namespace dynalabel::ui {
namespace {

/// Where the starter models are looked for next to (see learning::findStarterModel).
std::filesystem::path applicationDir() {
  return QCoreApplication::applicationDirPath().toStdString();
}

}  // namespace

void MainWindow::exportDialog() {
  if (!session_->hasProject()) return;
  ExportDialog d(*session_, this);
  if (d.exec() != QDialog::Accepted) return;
  const auto options = d.options();
  if (options.out_dir.empty()) {
    showError(tr("Choose a folder to export into."));
    return;
  }
  runner_->start(tr("Export"), exportJob(session_->projectPath(), options));
}

int MainWindow::runLabeler() {
  if (!session_->hasProject() || !session_->hasSequence()) {
    showError(tr("Open a project with a sequence first."));
    return 0;
  }
  return runner_->start(
      tr("Automatic labeler"),
      labelerJob(session_->projectPath(), session_->sequenceId(), AppSettings::labelerConfig()),
      [this](const QString&) {
        // Show the new automatic set.
        std::int64_t newest = 0;
        for (const auto& s : session_->project().labelSets(session_->sequenceId()))
          if (s.kind == store::LabelSetKind::Auto) newest = s.id;
        if (newest) session_->setShownSet(newest);
        session_->refreshSets();
        // The demo goes on to the review: automatic labels against the truth.
        if (demo_running_) {
          demo_running_ = false;
          for (const auto& s : session_->project().labelSets(session_->sequenceId()))
            if (s.kind == store::LabelSetKind::GroundTruth && newest) computeIou(newest, s.id);
        }
      });
}

void MainWindow::trainDialog() {
  if (!session_->hasProject()) {
    showError(tr("Open a project with labelled sequences first."));
    return;
  }
  TrainDialog d(*session_, this);
  if (d.exec() != QDialog::Accepted) return;
  trainModel(d.trainSets(), d.validationSets(), d.config(), d.modelPath());
}

int MainWindow::trainModel(const std::vector<std::int64_t>& train_sets,
                           const std::vector<std::int64_t>& val_sets,
                           const learning::TrainConfig& config, const QString& model_path) {
  if (!session_->hasProject()) return 0;
  if (train_sets.empty()) {
    showError(tr("Choose at least one label set to train on."));
    return 0;
  }
  learning::TrainConfig resolved = config;
  if (!resolved.init_from.empty()) {
    // 'starter': the shipped model whose input the training asks for (as train --init-from).
    try {
      resolved.init_from = learning::resolveModel(resolved.init_from, applicationDir(),
                                                  !resolved.residual_offsets.empty());
    } catch (const Error& e) {
      showError(QString::fromStdString(e.what()));
      return 0;
    }
  }
  QDir().mkpath(QFileInfo(model_path).absolutePath());
  return runner_->start(
      tr("Training 3D-MiniNet"),
      trainJob(session_->projectPath(), train_sets, val_sets, resolved, model_path),
      [this, model_path](const QString&) { last_model_ = model_path; });
}

void MainWindow::inferenceDialog() {
  if (!session_->hasProject() || !session_->hasSequence()) {
    showError(tr("Open a project with a sequence first."));
    return;
  }
  const QString start = last_model_.isEmpty()
                            ? QFileInfo(session_->projectPath()).absoluteDir().filePath("models")
                            : last_model_;
  const QString model = QFileDialog::getOpenFileName(this, tr("Run 3D-MiniNet"), start,
                                                     tr("3D-MiniNet models (*.pt)"));
  if (!model.isEmpty()) runInference(model);
}

int MainWindow::runStarterModel() {
  if (!session_->hasProject() || !session_->hasSequence()) {
    showError(tr("Open a project with a sequence first."));
    return 0;
  }
  const Sequence* sequence = session_->sequence();
  const bool has_poses = sequence && !sequence->trajectory().empty();
  try {
    return runInference(
        QString::fromStdString(learning::findStarterModel(applicationDir(), has_poses).string()));
  } catch (const Error& e) {
    showError(QString::fromStdString(e.what()));
    return 0;
  }
}

int MainWindow::runInference(const QString& model_path) {
  if (!session_->hasProject() || !session_->hasSequence()) {
    showError(tr("Open a project with a sequence first."));
    return 0;
  }
  const std::int64_t before = session_->shownSet();
  pipeline::InferenceOptions options;  // the poses refined for a comparing model, as the CLI's
  options.predictor.flip_average = flip_average_->isChecked();
  options.temporal_fusion = temporal_fusion_->isChecked();
  return runner_->start(
      tr("3D-MiniNet inference"),
      inferenceJob(session_->projectPath(), session_->sequenceId(), model_path, options),
      [this, before](const QString&) {
        std::int64_t newest = 0;
        for (const auto& s : session_->project().labelSets(session_->sequenceId()))
          if (s.kind == store::LabelSetKind::Model) newest = std::max(newest, s.id);
        session_->refreshSets();
        if (!newest) return;
        // The model's labels, with the difference to the set shown before one click away.
        session_->setShownSet(newest);
        if (before > 0) session_->setCompareSet(before);
      });
}

int MainWindow::runOdometryComparison(std::optional<std::int64_t> labels) {
  if (!session_->hasProject() || !session_->hasSequence()) {
    showError(tr("Open a project with a sequence first."));
    return 0;
  }
  auto maps = std::make_shared<OdometryMaps>();
  return runner_->start(labels ? tr("LOAM and dynamic-aware LOAM") : tr("LOAM"),
                        odometryJob(session_->projectPath(), session_->sequenceId(), labels,
                                    trajectory_dock_->deskewPasses(), maps),
                        [this, maps](const QString&) {
                          trajectory_dock_->refresh();
                          trajectory_dock_->show();
                          trajectory_dock_->raise();
                          // The map is offered (View menu), not switched on: no view change
                          // the user did not ask for.
                          cloud_view_->setOdometryMap(maps->map_points, maps->discarded_points);
                          show_map_->setEnabled(true);
                          cloud_view_->setShowOdometryMap(show_map_->isChecked());
                          statusBar()->showMessage(
                              tr("The LOAM map with the dynamic points left out: View menu"),
                              10000);
                        });
}

int MainWindow::computeIou(std::int64_t pred, std::int64_t truth) {
  if (!session_->hasProject()) return 0;
  return runner_->start(
      tr("IoU review"),
      evaluationJob(session_->projectPath(), pred, truth, evaluation::EvalOptions{}),
      [this](const QString&) {
        review_dock_->showMetrics();
        overview_dock_->refresh();
      });
}

void MainWindow::startDemo(const QString& folder) {
  const QString dir = folder.isEmpty() ? defaultDemoFolder() : folder;
  AppSettings::setDemoShown(true);
  session_->closeProject();
  runner_->start(tr("Demo: simulating a crowd"), demoJob(dir), [this](const QString& project) {
    if (!openProject(project)) return;
    demo_running_ = true;
    runLabeler();
    setColorMode(ColorMode::Labels);
  });
}

}  // namespace dynalabel::ui
