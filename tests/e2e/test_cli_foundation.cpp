// The CLI as users run it: simulate, info, --version, and one-line errors for bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
