#include "ui/demo.hpp"

#include <QDir>
#include <QStandardPaths>

#include "core/pipeline/import_sequence.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/simulate_sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::ui {

QString defaultDemoFolder() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath("demo");
}

QString createDemoProject(const QString& folder, const jobs::JobContext& context) {
  QDir(folder).removeRecursively();
  QDir().mkpath(folder);
  sim::SimulationConfig config;
  config.scenario = sim::Scenario::Crowd;
  config.scans = kDemoScans;
  config.seed = 1;
  const auto summary =
      sim::simulateSequence(config, QDir(folder).filePath("crowd").toStdString(), context);
  const QString project_path = QDir(folder).filePath("demo.dlproj");
  store::Project project(project_path.toStdString(), store::Project::Mode::CreateOrOpen);
  const auto sequence = openSequence(summary.sequence_path);
  pipeline::ImportedLabels truth{store::LabelSetKind::GroundTruth, "simulator ground truth",
                                 "simulator", "{\"scenario\":\"crowd\",\"seed\":1}"};
  pipeline::importSequence(project, *sequence, "simulated town", truth, context);
  return project_path;
}

}  // namespace dynalabel::ui
