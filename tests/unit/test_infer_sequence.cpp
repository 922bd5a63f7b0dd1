// Inference over a sequence in the project: fused in both directions, the pass forwards stores
// each scan as it goes, so a job cancelled in the pass backwards leaves every scan labelled (the
// scans it had not reached as fused forwards), and nothing is lost.
#include <gtest/gtest.h>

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
  for (const auto& s : project.labelSets(id)) cancelled_set = std::max(cancelled_set, s.id);
  ASSERT_GT(cancelled_set, forwards.label_set_id);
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

}  // namespace
}  // namespace dynalabel::pipeline
