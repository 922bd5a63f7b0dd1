// dynalabel-cli odometry and traj-eval on simulated sequences: dynamic-aware LOAM with
// ground-truth labels drifts less in a crowd and equals standard LOAM in a static scene.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/trajectory_io.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::runCli;
using test::runJson;

double meanError(const json& run) {
  return run["against_sequence_poses"]["mean_translation_percent"].get<double>();
}

class OdometryCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    runJson({"simulate", "--out", seq("crowd"), "--scenario", "crowd", "--scans", "60", "--seed",
             "3", "--json"});
    runJson({"simulate", "--out", seq("static"), "--scenario", "static", "--scans", "30", "--seed",
             "4", "--json"});
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string seq(const std::string& name) { return (*dir_ / name).string(); }
  static std::string file(const std::string& name) { return (*dir_ / name).string(); }
  static test::TempDir* dir_;
};
test::TempDir* OdometryCli::dir_ = nullptr;

TEST_F(OdometryCli, DynamicAwareLoamDriftsLessInACrowd) {
  const json standard = runJson({"odometry", seq("crowd"), "--out", file("std.txt"), "--json"});
  const json aware = runJson({"odometry", seq("crowd"), "--out", file("aware.txt"),
                              "--dynamic-aware", "--gt-labels", "--json"});
  EXPECT_EQ(standard["scans"], 60);
  EXPECT_FALSE(standard["dynamic_aware"].get<bool>());
  EXPECT_TRUE(aware["dynamic_aware"].get<bool>());
  EXPECT_GT(aware["discarded_feature_fraction"].get<double>(), 0.01);
  EXPECT_EQ(standard["discarded_feature_fraction"].get<double>(), 0.0);
  EXPECT_GT(standard["odometry_seconds_per_scan"].get<double>(), 0.0);
  std::cout << "crowd: standard LOAM " << meanError(standard) << " %, dynamic-aware "
            << meanError(aware) << " %; ATE " << standard["against_sequence_poses"]["ate_rmse_m"]
            << " vs " << aware["against_sequence_poses"]["ate_rmse_m"] << " m\n";
  EXPECT_LT(meanError(aware), meanError(standard));
  EXPECT_LT(aware["against_sequence_poses"]["ate_rmse_m"].get<double>(),
            standard["against_sequence_poses"]["ate_rmse_m"].get<double>());
  // Walking pace: a few per cent of relative error at most, not a lost track.
  EXPECT_LT(meanError(aware), 10.0);

  // traj-eval reads the written file and agrees with the run's own report.
  const json eval =
      runJson({"traj-eval", "--est", file("aware.txt"), "--gt", seq("crowd"), "--json"});
  EXPECT_NEAR(eval["mean_translation_percent"].get<double>(), meanError(aware), 1e-6);
  EXPECT_EQ(eval["matched_by"], "index");
  EXPECT_EQ(eval["segments"].size(), 4u);
  const Trajectory written = io::readTrajectory(file("aware.txt"), io::TrajectoryFormat::Kitti);
  EXPECT_EQ(written.size(), 60u);
}

TEST_F(OdometryCli, StaticSceneGivesTheSameTrajectoryWithOrWithoutLabels) {
  const json standard = runJson({"odometry", seq("static"), "--out", file("s-std.tum"), "--json"});
  const json aware = runJson({"odometry", seq("static"), "--out", file("s-aware.tum"),
                              "--dynamic-aware", "--gt-labels", "--json"});
  EXPECT_NEAR(meanError(aware), meanError(standard), 1e-9);
  EXPECT_EQ(aware["discarded_feature_fraction"].get<double>(), 0.0);
  // TUM files carry stamps: traj-eval pairs by stamp and finds every pose.
  const json eval =
      runJson({"traj-eval", "--est", file("s-std.tum"), "--gt", seq("static"), "--json"});
  EXPECT_EQ(eval["matched_by"], "stamp");
  EXPECT_EQ(eval["matched_poses"], 30);
  EXPECT_NEAR(eval["mean_translation_percent"].get<double>(), meanError(standard), 1e-3);
  const json kitti = runJson({"traj-eval", "--est", file("s-std.tum"), "--gt", file("s-aware.tum"),
                              "--segments", "0.5,1", "--json"});
  EXPECT_NEAR(kitti["mean_translation_percent"].get<double>(), 0.0, 1e-9);
}

TEST_F(OdometryCli, LabelsFromAProjectSetAndTheTrajectoryIsStored) {
  const std::string project = file("p.dlproj");
  runJson({"import", seq("crowd"), "--project", project, "--labels-as", "ground_truth", "--json"});
  const json label = runJson({"label", seq("crowd"), "--project", project, "--json"});
  const std::string set = std::to_string(label["label_set_id"].get<std::int64_t>());
  const json aware = runJson({"odometry", "--project", project, "--set", set, "--dynamic-aware",
                              "--out", file("auto.txt"), "--json"});
  EXPECT_TRUE(aware["dynamic_aware"].get<bool>());
  EXPECT_GT(aware["discarded_feature_fraction"].get<double>(), 0.0);
  store::Project p(project, store::Project::Mode::ReadOnly);
  const auto stored = p.trajectories(p.labelSet(std::stoll(set)).sequence_id);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].kind, "loam-dynamic-aware");
  EXPECT_EQ(p.loadTrajectory(stored[0].id).size(), 60u);
}

TEST_F(OdometryCli, BadRequestsAreClearErrors) {
  auto no_labels = runCli({"odometry", seq("static"), "--out", file("x.txt"), "--dynamic-aware"});
  EXPECT_EQ(no_labels.exit_code, 1);
  EXPECT_NE(no_labels.err.find("--dynamic-aware needs"), std::string::npos) << no_labels.err;
  auto passes = runCli({"odometry", seq("static"), "--out", file("x.txt"), "--deskew-passes", "0"});
  EXPECT_EQ(passes.exit_code, 1);
  EXPECT_NE(passes.err.find("deskew passes must be between 1 and 10"), std::string::npos)
      << passes.err;
  auto missing = runCli({"traj-eval", "--est", file("nothing.txt"), "--gt", seq("static")});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nothing.txt"), std::string::npos) << missing.err;
  test::writeText(*dir_ / "bad.txt", "1 0 0 0 0 1 0 0 0 0 1\n");
  auto bad = runCli({"traj-eval", "--est", file("bad.txt"), "--gt", seq("static")});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.txt"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace dynalabel
