// The CLI and the GUI run each user action through one code path (core/pipeline): the same
// action on the same sequence, once through `dynalabel-cli` and once through the GUI's job, stores
// the same results.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/occupancy/labeler_config.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"
#include "ui/jobs/gui_jobs.hpp"

namespace dynalabel {
namespace {

class SharedActions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    const auto sim = test::runJson(
        {"simulate", "--out", (*dir_ / "sim").string(), "--scans", "12", "--seed", "5", "--json"});
    sequence_ = sim["sequence"].get<std::string>();
    for (const char* name : {"cli.dlproj", "gui.dlproj"})
      test::runJson({"import", sequence_, "--project", (*dir_ / name).string(), "--labels-as",
                     "ground_truth", "--json"});
    // The action under test: labelling, once through each front end (each test of this suite
    // runs in its own process, so every one starts from here).
    test::runJson(
        {"label", sequence_, "--project", project("cli.dlproj"), "--threads", "1", "--json"});
    occupancy::LabelerConfig config;
    config.threads = 1;
    gui_label_message_ =
        ui::labelerJob(QString::fromStdString(project("gui.dlproj")), 1, config)(jobs::JobContext{})
            .toStdString();
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string project(const char* name) { return (*dir_ / name).string(); }
  /// The newest set of `kind` in a project.
  static store::LabelSetRecord newest(store::Project& p, store::LabelSetKind kind) {
    store::LabelSetRecord found;
    for (const auto& s : p.labelSets())
      if (s.kind == kind) found = s;
    EXPECT_GT(found.id, 0) << "no " << store::toString(kind) << " set";
    return found;
  }
  /// A label set's parameters without what depends on the run's timing.
  static nlohmann::json timelessParams(const std::string& params) {
    auto j = nlohmann::json::parse(params);
    j.erase("seconds_per_scan");
    return j;
  }

  static test::TempDir* dir_;
  static std::string sequence_, gui_label_message_;
};
test::TempDir* SharedActions::dir_ = nullptr;
std::string SharedActions::sequence_, SharedActions::gui_label_message_;

TEST_F(SharedActions, LabellingStoresTheSameSetFromTheCliAndTheGui) {
  EXPECT_NE(gui_label_message_.find("moving objects"), std::string::npos) << gui_label_message_;

  store::Project cli(project("cli.dlproj"), store::Project::Mode::Open);
  store::Project gui(project("gui.dlproj"), store::Project::Mode::Open);
  const auto a = newest(cli, store::LabelSetKind::Auto), b = newest(gui, store::LabelSetKind::Auto);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(timelessParams(a.params), timelessParams(b.params));
  std::size_t moving = 0;
  for (std::size_t i = 0; i < 12; ++i) {
    const auto la = cli.loadLabels(a.id, i), lb = gui.loadLabels(b.id, i);
    ASSERT_TRUE(la && lb) << "scan " << i;
    EXPECT_EQ(*la, *lb) << "scan " << i;
    EXPECT_EQ(*cli.loadFlags(a.id, i), *gui.loadFlags(b.id, i)) << "scan " << i;
    for (const Label l : *la) moving += label::isMoving(l) ? 1 : 0;
  }
  EXPECT_GT(moving, 500u) << "the crowd's walkers are labelled";
}

TEST_F(SharedActions, EvaluationStoresTheSameMetricsFromTheCliAndTheGui) {
  store::Project cli(project("cli.dlproj"), store::Project::Mode::Open);
  store::Project gui(project("gui.dlproj"), store::Project::Mode::Open);
  const auto cli_pred = newest(cli, store::LabelSetKind::Auto);
  const auto gui_pred = newest(gui, store::LabelSetKind::Auto);
  const auto cli_truth = newest(cli, store::LabelSetKind::GroundTruth);
  const auto gui_truth = newest(gui, store::LabelSetKind::GroundTruth);
  ASSERT_GT(cli_pred.id, 0);
  ASSERT_GT(gui_pred.id, 0);
  const auto report = test::runJson(
      {"eval", "--project", project("cli.dlproj"), "--pred-set", std::to_string(cli_pred.id),
       "--gt-set", std::to_string(cli_truth.id), "--min-travel", "0.5", "--json"});
  evaluation::EvalOptions options;
  options.min_travel_m = 0.5;
  const QString done = ui::evaluationJob(QString::fromStdString(project("gui.dlproj")), gui_pred.id,
                                         gui_truth.id, options)(jobs::JobContext{});
  // The jobs dock also says how much is found at each distance, as eval's range bands.
  const QString first_band =
      QStringLiteral("0.5-5 m %1")
          .arg(report["pooled_by_range"][0]["recall"].get<double>(), 0, 'f', 2);
  EXPECT_TRUE(done.contains(first_band)) << done.toStdString();
  EXPECT_TRUE(done.contains(QStringLiteral(", 15-20 m "))) << done.toStdString();

  const auto a = cli.metrics(cli_pred.id, cli_truth.id), b = gui.metrics(gui_pred.id, gui_truth.id);
  ASSERT_EQ(a.size(), 13u) << "12 scans and the summary";
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].scan, b[k].scan);
    EXPECT_EQ(a[k].tp, b[k].tp);
    EXPECT_EQ(a[k].fp, b[k].fp);
    EXPECT_EQ(a[k].fn, b[k].fn);
    EXPECT_EQ(a[k].protocol, b[k].protocol) << "the GUI honours --min-travel's option too";
  }
  EXPECT_GT(report["pooled_iou"].get<double>(), 0.7);
}

TEST_F(SharedActions, LabellingAgainMakesASetWithItsOwnName) {
  test::runJson(
      {"label", sequence_, "--project", project("cli.dlproj"), "--threads", "1", "--json"});
  store::Project cli(project("cli.dlproj"), store::Project::Mode::Open);
  std::vector<std::string> names;
  for (const auto& s : cli.labelSets())
    if (s.kind == store::LabelSetKind::Auto) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"auto", "auto 2"}));
}

}  // namespace
}  // namespace dynalabel
