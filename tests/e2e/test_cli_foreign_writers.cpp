// Sequences dynalabel did not write: a small Python writer in the style of other people's
// converters (tests/e2e/writers/foreign_kitti_writer.py) rewrites a simulated sequence without
// dynalabel's point_info side-car or dynalabel.json, in the sensor's firing order, with
// camera-frame poses. Every command must read it, and label it as well as the original.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;
using test::runJson;

struct Style {
  const char* name;    ///< writer style
  const char* sensor;  ///< simulated sensor
  const char* rings_from;
  const char* extension;  ///< what the reader must say it extended
};

void PrintTo(const Style& s, std::ostream* os) {
  *os << s.name << " writer, " << s.sensor;
}

class ForeignWriter : public ::testing::TestWithParam<Style> {
 protected:
  void SetUp() override {
    const Style s = GetParam();
    original_ = (dir_ / "original").string();
    foreign_ = (dir_ / "foreign" / "sequences" / "00").string();
    runJson({"simulate", "--out", original_, "--scenario", "crowd", "--scans", "12", "--seed", "21",
             "--sensor", s.sensor, "--json"});
    const std::string cmd = std::string(DYNALABEL_PYTHON) + " " + DYNALABEL_FOREIGN_WRITER + " " +
                            s.name + " " + original_ + "/sequences/00 " + foreign_;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ASSERT_FALSE(fs::exists(fs::path(foreign_) / "point_info"));
    ASSERT_FALSE(fs::exists(fs::path(foreign_) / "dynalabel.json"));
  }
  /// Mean IoU of the labeller's output; `config` (a JSON text) or its defaults.
  double labelAndScore(const std::string& sequence, const std::string& name,
                       const std::string& config = "") {
    const std::string out = (dir_ / name).string();
    std::vector<std::string> args{"label", sequence, "--out", out, "--threads", "1", "--json"};
    if (!config.empty()) {
      const fs::path file = dir_ / (name + ".json");
      test::writeText(file, config);
      args.insert(args.end(), {"--config", file.string()});
    }
    runJson(args);
    return runJson({"eval", "--pred", out, "--gt", sequence, "--json"})["mean_iou"].get<double>();
  }
  test::TempDir dir_;
  std::string original_, foreign_;
};

TEST_P(ForeignWriter, InfoRecoversTheSensorAndSaysTheTrajectoryWasExtended) {
  const Style s = GetParam();
  const json info = runJson({"info", foreign_, "--json"});
  EXPECT_EQ(info["sensor"], s.sensor);
  EXPECT_EQ(info["image_coordinates"], s.rings_from);
  EXPECT_TRUE(info["has_poses"].get<bool>());
  EXPECT_TRUE(info["damaged_files"].empty());
  int extended = 0;
  for (const auto& note : info["notes"]) {
    const std::string text = note;
    if (text.find("trajectory extended") == std::string::npos) continue;
    ++extended;
    EXPECT_NE(text.find(s.extension), std::string::npos) << text;
  }
  EXPECT_EQ(extended, 1) << info["notes"].dump();
}

TEST_P(ForeignWriter, LabelsItAsWellAsTheSameScenesInDynalabelsOwnFiles) {
  // What the reader decides is the occupancy evidence (the paper's method): it must come out the
  // same from both files. Tracks build on it with decisions that tip either way on a point moved
  // by a millimetre (here one walker beside the sensor holds most moving points, so one track
  // decides 0.06 of IoU); from the foreign files they must still add to the evidence.
  const std::string evidence_only = R"({"beyond_paper": {"tracks": false}})";
  const double foreign_evidence = labelAndScore(foreign_, "foreign-evidence", evidence_only);
  const double original_evidence = labelAndScore(original_, "original-evidence", evidence_only);
  EXPECT_NEAR(foreign_evidence, original_evidence, 0.02);
  const double foreign = labelAndScore(foreign_, "foreign-labels");
  EXPECT_GE(foreign, 0.4);
  EXPECT_GE(foreign, foreign_evidence);
  const json report = json::parse(test::readText(dir_ / "foreign-labels" / "labeler.json"));
  ASSERT_EQ(report["sequence_notes"].size(), 1u);
  EXPECT_NE(report["sequence_notes"][0].get<std::string>().find("extended"), std::string::npos);
}

TEST_P(ForeignWriter, ImportsAndLabelsIntoAProject) {
  const std::string project = (dir_ / "p.dlproj").string();
  const auto imported = runCli({"import", foreign_, "--project", project});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const json label = runJson({"label", foreign_, "--project", project, "--json"});
  EXPECT_EQ(label["scans"], 12);
  EXPECT_GT(label["dynamic_points"].get<int>(), 0);
}

// The starter model reads the foreign files as it reads dynalabel's own: rings and columns
// recovered from the points, and (kitti style) intensity in another unit, 0-1 reflectance.
TEST_P(ForeignWriter, TheStarterModelFindsTheMovingPointsAsInDynalabelsOwnFiles) {
  const std::string project = (dir_ / "model.dlproj").string();
  auto starterIou = [&](const std::string& sequence, const std::string& location) {
    const json imported = runJson({"import", sequence, "--project", project, "--location", location,
                                   "--labels-as", "ground_truth", "--json"});
    const json inferred =
        runJson({"infer", "--project", project, "--sequence",
                 std::to_string(imported["sequence_id"].get<std::int64_t>()), "--json"});
    return runJson({"eval", "--project", project, "--pred-set",
                    std::to_string(inferred["label_set_id"].get<std::int64_t>()), "--gt-set",
                    std::to_string(imported["label_set_id"].get<std::int64_t>()),
                    "--json"})["pooled_iou"]
        .get<double>();
  };
  const double original = starterIou(original_, "original");
  const double foreign = starterIou(foreign_, "foreign");
  std::cout << GetParam().name << " writer: starter model IoU " << foreign
            << ", on dynalabel's own files " << original << "\n";
  EXPECT_GT(original, 0.2);
  EXPECT_NEAR(foreign, original, 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Styles, ForeignWriter,
    ::testing::Values(Style{"ouster", "os1-64", "elevation", "0.100 s after the last pose"},
                      Style{"kitti", "hdl-64", "scan order",
                            "0.050 s before the first pose and 0.050 s after the last pose"}),
    [](const auto& style) { return std::string(style.param.name); });

}  // namespace
}  // namespace dynalabel
