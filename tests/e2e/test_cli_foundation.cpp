// The CLI as users run it: simulate, info, --version, and one-line errors for bad input.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
using test::runCli;

TEST(Cli, VersionAndHelp) {
  const auto v = runCli({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("dynalabel-cli 0."), std::string::npos) << v.out;
  const auto h = runCli({"--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("simulate"), std::string::npos);
  EXPECT_NE(runCli({}).exit_code, 0);  // a subcommand is required
}

TEST(Cli, SimulateThenInfoDescribeTheSameSequence) {
  test::TempDir tmp;
  const auto sim = runCli({"simulate", "--out", tmp.path().string(), "--scenario", "mixed",
                           "--scans", "4", "--seed", "3", "--json"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto s = nlohmann::json::parse(sim.out);
  EXPECT_EQ(s["scans"], 4);
  EXPECT_GT(s["moving_points"].get<int>(), 0);
  const auto info = runCli({"info", tmp.path().string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["format"], "semantic-kitti");
  EXPECT_EQ(j["sensor"], "os1-64");
  EXPECT_EQ(j["scans"], 4);
  EXPECT_EQ(j["labelled_scans"], 4);
  EXPECT_EQ(j["has_poses"], true);
  EXPECT_NEAR(j["trajectory_length_m"].get<double>(), 0.36, 0.12);  // 1.2 m/s for 0.3 s
}

TEST(Cli, StaticScenarioHasNoMovingPoints) {
  test::TempDir tmp;
  const auto sim = runCli(
      {"simulate", "--out", tmp.path().string(), "--scenario", "static", "--scans", "2", "--json"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(nlohmann::json::parse(sim.out)["moving_points"], 0);
}

// Returns within 2 m of the sensor and within 0.5 m of its height, summed over the scans.
std::size_t nearReturns(const std::string& path) {
  const auto sequence = openSequence(path);
  std::size_t near = 0;
  for (std::size_t i = 0; i < sequence->size(); ++i) {
    const auto scan = sequence->readScan(i);
    for (std::size_t k = 0; k < scan.size(); ++k)
      near += scan.hasReturn(k) && scan.range(k) < 2.0f && std::abs(scan.xyz[k].z()) < 0.5f;
  }
  return near;
}

TEST(Cli, WallsBesideThePathAreSeenAMetreOrSoFromTheSensor) {
  test::TempDir tmp;
  const std::string plain = (tmp.path() / "plain").string(),
                    walls = (tmp.path() / "walls").string();
  for (const auto& [out, count] : {std::pair{plain, "0"}, std::pair{walls, "2"}}) {
    const auto sim = runCli({"simulate", "--out", out, "--scenario", "static", "--scans", "3",
                             "--seed", "4", "--walls-beside-path", count, "--json"});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  // A wall 0.7-1.5 m away, 3-8 m long, fills a wide share of the view at the sensor's height.
  EXPECT_GT(nearReturns(walls), nearReturns(plain) + 3 * 10000);
  std::ifstream recorded_file(std::filesystem::path(walls) / "simulation.json");
  const auto recorded = nlohmann::json::parse(recorded_file);
  EXPECT_EQ(recorded["population"]["walls_beside_path"], 2);
  const auto bad =
      runCli({"simulate", "--out", (tmp.path() / "bad").string(), "--walls-beside-path", "-1"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--walls-beside-path needs a count"), std::string::npos) << bad.err;
}

TEST(Cli, BadInputExitsNonZeroWithOneLineReason) {
  const auto missing = runCli({"info", "/nonexistent/sequence"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "dynalabel-cli: error: /nonexistent/sequence: no such file or folder\n");
  test::TempDir tmp;
  const auto bad = runCli({"simulate", "--out", tmp.path().string(), "--scenario", "party"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("unknown scenario 'party'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace dynalabel
