// Inference over a sequence in the project: fused in both directions, the pass forwards stores
// each scan as it goes, so a job cancelled in the pass backwards leaves every scan labelled (the
// scans it had not reached as fused forwards), and nothing is lost; the set's parameters say how
// far the pass backwards came.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/learning/starter_model.hpp"
#include "core/pipeline/import_sequence.hpp"
#include "core/pipeline/infer_sequence.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/simulate_sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::pipeline {
namespace {

TEST(InferSequence, CancelledInThePassBackwardsItLeavesEveryScanLabelled) {
  test::TempDir tmp;
  sim::SimulationConfig config;
  config.scenario = sim::Scenario::Crowd;
  config.seed = 941;
  config.scans = 6;
  const auto simulated = sim::simulateSequence(config, tmp / "crowd");
  store::Project project((tmp / "p.dlproj").string(), store::Project::Mode::CreateOrOpen);
  const auto sequence = openSequence(simulated.sequence_path);
  const std::int64_t id = importSequence(project, *sequence, "crowd", std::nullopt).sequence_id;
  const std::string model = learning::findStarterModel({}, /*compares_scans=*/true).string();

  InferenceOptions forwards_only;
  forwards_only.fuse_both_directions = false;
  const InferenceReport forwards = inferSequence(project, id, *sequence, model, forwards_only, "t");
  ASSERT_FALSE(forwards.fused_both_directions);

  jobs::CancelToken cancel;
  const jobs::JobContext context(
      [&](const jobs::Progress& p) {
        if (p.stage == "fuse backwards" && p.done == 2) cancel.cancel();
      },
      cancel);
  EXPECT_THROW(inferSequence(project, id, *sequence, model, InferenceOptions{}, "t", context),
               Cancelled);
  std::int64_t cancelled_set = 0;
  nlohmann::json cancelled_params;
  for (const auto& s : project.labelSets(id))
    if (s.id > cancelled_set) {
      cancelled_set = s.id;
      cancelled_params = nlohmann::json::parse(s.params);
    }
  ASSERT_GT(cancelled_set, forwards.label_set_id);
  EXPECT_FALSE(cancelled_params.at("fused_both_directions").get<bool>());
  EXPECT_EQ(cancelled_params.at("scans_fused_backwards").get<std::size_t>(), 2U);
  for (std::size_t i = 0; i < config.scans; ++i) {
    const auto labels = project.loadLabels(cancelled_set, i);
    const auto probability = project.loadFlags(cancelled_set, i);
    ASSERT_TRUE(labels && probability) << "scan " << i;
    ASSERT_EQ(labels->size(), sequence->readScan(i).size());
    // The last two scans were fused backwards; the scans before them kept their fusion forwards.
    if (i + 2 < config.scans) {
      EXPECT_EQ(*labels, *project.loadLabels(forwards.label_set_id, i)) << "scan " << i;
      EXPECT_EQ(*probability, *project.loadFlags(forwards.label_set_id, i)) << "scan " << i;
    }
  }
}

TEST(InferSequence, ASetFusedInBothDirectionsThroughoutSaysSo) {
  test::TempDir tmp;
  sim::SimulationConfig config;
  config.scenario = sim::Scenario::Crowd;
  config.seed = 942;
  config.scans = 4;
  const auto simulated = sim::simulateSequence(config, tmp / "crowd");
  store::Project project((tmp / "p.dlproj").string(), store::Project::Mode::CreateOrOpen);
  const auto sequence = openSequence(simulated.sequence_path);
  const std::int64_t id = importSequence(project, *sequence, "crowd", std::nullopt).sequence_id;
  const std::string model = learning::findStarterModel({}, /*compares_scans=*/true).string();

  const InferenceReport both =
      inferSequence(project, id, *sequence, model, InferenceOptions{}, "t");
  ASSERT_TRUE(both.fused_both_directions);
  nlohmann::json params;
  for (const auto& s : project.labelSets(id))
    if (s.id == both.label_set_id) params = nlohmann::json::parse(s.params);
  ASSERT_TRUE(params.is_object());
  EXPECT_TRUE(params.at("fused_both_directions").get<bool>());
  EXPECT_EQ(params.at("scans_fused_backwards").get<std::size_t>(), config.scans);
}

}  // namespace
}  // namespace dynalabel::pipeline
