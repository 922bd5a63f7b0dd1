// The project workflow from the command line: import, label into the project, evaluate stored
// sets, export curated datasets in every format and read them back.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/common/file_util.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;
using test::runJson;

class ProjectWorkflow : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    runJson(
        {"simulate", "--out", (*dir_ / "hall").string(), "--scans", "12", "--seed", "3", "--json"});
    runJson({"simulate", "--out", (*dir_ / "plaza").string(), "--scans", "10", "--seed", "4",
             "--scenario", "mixed", "--json"});
    project_ = (*dir_ / "p.dlproj").string();
    gt_hall_ = runJson({"import", (*dir_ / "hall").string(), "--project", project_, "--location",
                        "hall", "--labels-as", "ground_truth", "--json"})["label_set_id"];
    gt_plaza_ = runJson({"import", (*dir_ / "plaza").string(), "--project", project_, "--location",
                         "plaza", "--labels-as", "ground_truth", "--json"})["label_set_id"];
    auto_hall_ = runJson(
        {"label", (*dir_ / "hall").string(), "--project", project_, "--json"})["label_set_id"];
    auto_plaza_ = runJson(
        {"label", (*dir_ / "plaza").string(), "--project", project_, "--json"})["label_set_id"];
  }
  static void TearDownTestSuite() { delete dir_; }
  static test::TempDir* dir_;
  static std::string project_;
  static std::int64_t gt_hall_, gt_plaza_, auto_hall_, auto_plaza_;
};
test::TempDir* ProjectWorkflow::dir_ = nullptr;
std::string ProjectWorkflow::project_;
std::int64_t ProjectWorkflow::gt_hall_ = 0, ProjectWorkflow::gt_plaza_ = 0,
             ProjectWorkflow::auto_hall_ = 0, ProjectWorkflow::auto_plaza_ = 0;

TEST_F(ProjectWorkflow, ImportLabelAndEvaluateInsideTheProject) {
  store::Project p(project_, store::Project::Mode::ReadOnly);
  ASSERT_EQ(p.sequences().size(), 2u);
  EXPECT_EQ(p.labelSet(auto_hall_).kind, store::LabelSetKind::Auto);
  EXPECT_TRUE(json::parse(p.labelSet(auto_hall_).params)["complete"].get<bool>());
  EXPECT_EQ(p.jobs().back().state, "done");
  const json eval =
      runJson({"eval", "--project", project_, "--pred-set", std::to_string(auto_hall_), "--gt-set",
               std::to_string(gt_hall_), "--json"});
  EXPECT_EQ(eval["scans"].size(), 12u);
  const auto stored =
      store::Project(project_, store::Project::Mode::ReadOnly).metrics(auto_hall_, gt_hall_);
  ASSERT_EQ(stored.size(), 13u);  // 12 scans and the pooled summary
  EXPECT_NEAR(stored.back().iou, eval["pooled_iou"].get<double>(), 1e-9);
  const auto mixed = runCli({"eval", "--project", project_, "--pred-set",
                             std::to_string(auto_hall_), "--gt-set", std::to_string(gt_plaza_)});
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.err.find("different sequences"), std::string::npos);
}

TEST_F(ProjectWorkflow, ReportTablesEverySetWithItsReviewAndPlotsIouPerScan) {
  const json eval =
      runJson({"eval", "--project", project_, "--pred-set", std::to_string(auto_hall_), "--gt-set",
               std::to_string(gt_hall_), "--json"});
  {
    store::Project p(project_, store::Project::Mode::Open);
    const auto hall = p.labelSet(auto_hall_).sequence_id;
    p.setReview(hall, 2, store::ReviewStatus::Accepted, "rev", "");
    p.setReview(hall, 6, store::ReviewStatus::Rejected, "rev", "legs");
  }
  const std::string out = (*dir_ / "report").string();
  const json r = runJson({"report", "--project", project_, "--out", out, "--json"});
  ASSERT_EQ(r["rows"].size(), 2u);  // one per automatic set; ground truths are not rows
  const json& hall = r["rows"][0];
  const json& plaza = r["rows"][1];
  EXPECT_EQ(hall["sequence"], "hall");
  EXPECT_EQ(hall["set_id"], auto_hall_);
  EXPECT_EQ(hall["truth_set_id"], gt_hall_);
  EXPECT_NEAR(hall["mean_iou"].get<double>(), eval["mean_iou"].get<double>(), 1e-9);
  EXPECT_NEAR(hall["pooled_iou"].get<double>(), eval["pooled_iou"].get<double>(), 1e-9);
  EXPECT_EQ(hall["accepted"], 1);
  EXPECT_EQ(hall["rejected"], 1);
  EXPECT_EQ(hall["to_do"], 10);
  // Still to look at: every scan but the accepted one, the worst first.
  const auto look = hall["to_look_at"].get<std::vector<std::size_t>>();
  ASSERT_EQ(look.size(), 11u);
  EXPECT_EQ(std::count(look.begin(), look.end(), 2u), 0);
  double worst = 2.0;
  std::size_t worst_scan = 0;
  for (const auto& s : eval["scans"])
    if (s["scan"] != 2 && s["iou"].get<double>() < worst) {
      worst = s["iou"].get<double>();
      worst_scan = s["scan"].get<std::size_t>();
    }
  EXPECT_EQ(look.front(), worst_scan);
  // The counts by distance the evaluation stored, as eval reported them.
  ASSERT_EQ(hall["pooled_by_range"].size(), eval["pooled_by_range"].size());
  ASSERT_FALSE(hall["pooled_by_range"].empty());
  for (std::size_t k = 0; k < eval["pooled_by_range"].size(); ++k)
    for (const char* field : {"from_m", "to_m", "tp", "fp", "fn", "tn", "recall"})
      EXPECT_EQ(hall["pooled_by_range"][k][field], eval["pooled_by_range"][k][field])
          << field << " of band " << k;
  EXPECT_TRUE(plaza["pooled_by_range"].empty());
  EXPECT_TRUE(plaza["mean_iou"].is_null());  // never evaluated
  EXPECT_EQ(plaza["to_look_at"].size(), 10u);
  // The same table as Markdown and CSV, one plot for the evaluated set.
  const std::string md = readTextFile(out + "/overview.md");
  char mean[16];
  std::snprintf(mean, sizeof mean, "%.3f", eval["mean_iou"].get<double>());
  EXPECT_NE(md.find("| hall | 12 | " + std::to_string(auto_hall_) + ": "), std::string::npos) << md;
  EXPECT_NE(md.find(mean), std::string::npos) << md;
  char near[32];
  std::snprintf(near, sizeof near, "0.5-5 m %.3f",
                eval["pooled_by_range"][0]["recall"].get<double>());
  EXPECT_NE(md.find(near), std::string::npos) << md;
  const std::string csv = readTextFile(out + "/overview.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find(",hall,12," + std::to_string(auto_hall_) + ","), std::string::npos) << csv;
  EXPECT_NE(csv.find(",recall_by_range\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(near), std::string::npos) << csv;
  const std::string png =
      readTextFile(out + "/iou_sequence1_set" + std::to_string(auto_hall_) + ".png");
  ASSERT_GT(png.size(), 2000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(out + "/iou_sequence2_set" + std::to_string(auto_plaza_) + ".png"));
}

TEST_F(ProjectWorkflow, SemanticKittiExportRoundTripsAndDescribesItself) {
  const std::string out = (*dir_ / "export-kitti").string();
  const json e = runJson({"export", "--project", project_, "--out", out, "--split",
                          "leave-one-location-out", "--json"});
  EXPECT_EQ(e["sequences"], 2);
  EXPECT_EQ(e["scans"], 22);
  const json manifest = json::parse(readTextFile(fs::path(out) / "manifest.json"));
  ASSERT_EQ(manifest["sequences"].size(), 2u);
  EXPECT_EQ(manifest["sequences"][0]["location"], "hall");
  EXPECT_EQ(manifest["sequences"][0]["label_set"][0]["kind"], "auto");
  EXPECT_TRUE(manifest["sequences"][0]["label_set"][0]["params"].contains("labeler"));
  EXPECT_EQ(manifest["sequences"][0]["scans"][3]["review"], "todo");
  ASSERT_EQ(manifest["splits"].size(), 2u);
  EXPECT_EQ(manifest["splits"][0]["test"][0], "sequences/00");
  // Re-import the exported sequence: its labels are the exported set's labels, point for point.
  const std::string reimport = (*dir_ / "reimport.dlproj").string();
  const json r = runJson({"import", out + "/sequences/00", "--project", reimport, "--labels-as",
                          "ground_truth", "--json"});
  store::Project original(project_, store::Project::Mode::ReadOnly),
      again(reimport, store::Project::Mode::ReadOnly);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_EQ(*again.loadLabels(r["label_set_id"], i), *original.loadLabels(auto_hall_, i)) << i;
  // A non-empty folder is refused unless forced; nothing half-written stays behind.
  const auto refused = runCli({"export", "--project", project_, "--out", out});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("not empty"), std::string::npos);
  runJson({"export", "--project", project_, "--out", out, "--force", "--json"});
  for (const auto& entry : fs::directory_iterator(dir_->path()))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos)
        << entry.path();
}

TEST_F(ProjectWorkflow, OnlyAcceptedScansAndRangeLimitsCurateTheExport) {
  {
    store::Project p(project_, store::Project::Mode::Open);
    const auto hall =
        p.findSequence(openSequence((*dir_ / "hall").string())->info().path).value().id;
    p.setReview(hall, 2, store::ReviewStatus::Accepted, "rev", "");
    p.setReview(hall, 5, store::ReviewStatus::Accepted, "rev", "");
    p.setReview(hall, 6, store::ReviewStatus::Rejected, "rev", "legs");
  }
  const std::string out = (*dir_ / "export-accepted").string();
  runJson({"export", "--project", project_, "--out", out, "--set", std::to_string(auto_hall_),
           "--only-accepted", "--max-range", "10", "--json"});
  const auto seq = openSequence(out);
  ASSERT_EQ(seq->size(), 2u);
  const json manifest = json::parse(readTextFile(fs::path(out) / "manifest.json"));
  EXPECT_EQ(manifest["sequences"][0]["scans"][1]["source"], 5);
  EXPECT_EQ(manifest["sequences"][0]["scans"][1]["review"], "accepted");
  const Scan s = seq->readScan(0);
  const auto labels = seq->readLabels(0);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.range(i) > 10.0f) {
      EXPECT_EQ(label::classOf((*labels)[i]), label::kUnlabeled);
    }
}

TEST_F(ProjectWorkflow, DoalsAndPcdExportsAreReadable) {
  const std::string pcd = (*dir_ / "export-pcd").string();
  runJson({"export", "--project", project_, "--out", pcd, "--format", "pcd", "--set",
           std::to_string(auto_plaza_), "--json"});
  const auto seq = openSequence(pcd + "/00");
  EXPECT_EQ(seq->info().format, "pcd");
  ASSERT_EQ(seq->size(), 10u);
  store::Project p(project_, store::Project::Mode::ReadOnly);
  EXPECT_EQ(*seq->readLabels(4), *p.loadLabels(auto_plaza_, 4));
  EXPECT_TRUE(seq->info().has_poses);
  const std::string doals = (*dir_ / "export-doals").string();
  runJson({"export", "--project", project_, "--out", doals, "--format", "doals", "--json"});
  EXPECT_TRUE(fs::exists(fs::path(doals) / "00" / "indices.csv"));
  EXPECT_TRUE(fs::exists(fs::path(doals) / "01" / "poses.tum"));
}

}  // namespace
}  // namespace dynalabel
