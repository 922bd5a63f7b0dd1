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

/// A simulated crowd imported into a fresh project, and the comparing starter to run on it.
struct CrowdProject {
  test::TempDir tmp;
  std::size_t scans;
  std::unique_ptr<store::Project> project;
  std::unique_ptr<Sequence> sequence;
  std::int64_t id = 0;
  std::string model = learning::findStarterModel({}, /*compares_scans=*/true).string();

  CrowdProject(std::uint64_t seed, std::size_t scan_count) : scans(scan_count) {
    sim::SimulationConfig config;
    config.scenario = sim::Scenario::Crowd;
    config.seed = seed;
    config.scans = scan_count;
    const auto simulated = sim::simulateSequence(config, tmp / "crowd");
    project = std::make_unique<store::Project>((tmp / "p.dlproj").string(),
                                               store::Project::Mode::CreateOrOpen);
    sequence = openSequence(simulated.sequence_path);
    id = importSequence(*project, *sequence, "crowd", std::nullopt).sequence_id;
  }

  /// Runs inference of the starter over the crowd, as author "t".
  InferenceReport infer(const InferenceOptions& options, const jobs::JobContext& context = {}) {
    return inferSequence(*project, id, *sequence, model, options, "t", context);
  }
};

TEST(InferSequence, CancelledInThePassBackwardsItLeavesEveryScanLabelled) {
  CrowdProject crowd(941, 6);
  store::Project& project = *crowd.project;

  InferenceOptions forwards_only;
  forwards_only.fuse_both_directions = false;
  const InferenceReport forwards = crowd.infer(forwards_only);
  ASSERT_FALSE(forwards.fused_both_directions);

  jobs::CancelToken cancel;
  const jobs::JobContext context(
      [&](const jobs::Progress& p) {
        if (p.stage == "fuse backwards" && p.done == 2) cancel.cancel();
      },
      cancel);
  EXPECT_THROW(crowd.infer(InferenceOptions{}, context), Cancelled);
  std::int64_t cancelled_set = 0;
  nlohmann::json cancelled_params;
  for (const auto& s : project.labelSets(crowd.id))
    if (s.id > cancelled_set) {
      cancelled_set = s.id;
      cancelled_params = nlohmann::json::parse(s.params);
    }
  ASSERT_GT(cancelled_set, forwards.label_set_id);
  EXPECT_FALSE(cancelled_params.at("fused_both_directions").get<bool>());
  EXPECT_EQ(cancelled_params.at("scans_fused_backwards").get<std::size_t>(), 2U);
  for (std::size_t i = 0; i < crowd.scans; ++i) {
    const auto labels = project.loadLabels(cancelled_set, i);
    const auto probability = project.loadFlags(cancelled_set, i);
    ASSERT_TRUE(labels && probability) << "scan " << i;
    ASSERT_EQ(labels->size(), crowd.sequence->readScan(i).size());
    // The last two scans were fused backwards; the scans before them kept their fusion forwards.
    if (i + 2 < crowd.scans) {
      EXPECT_EQ(*labels, *project.loadLabels(forwards.label_set_id, i)) << "scan " << i;
      EXPECT_EQ(*probability, *project.loadFlags(forwards.label_set_id, i)) << "scan " << i;
    }
  }
}

TEST(InferSequence, ASetFusedInBothDirectionsThroughoutSaysSo) {
  CrowdProject crowd(942, 4);

  const InferenceReport both = crowd.infer(InferenceOptions{});
  ASSERT_TRUE(both.fused_both_directions);
  nlohmann::json params;
  for (const auto& s : crowd.project->labelSets(crowd.id))
    if (s.id == both.label_set_id) params = nlohmann::json::parse(s.params);
  ASSERT_TRUE(params.is_object());
  EXPECT_TRUE(params.at("fused_both_directions").get<bool>());
  EXPECT_EQ(params.at("scans_fused_backwards").get<std::size_t>(), crowd.scans);
}

}  // namespace
}  // namespace dynalabel::pipeline
