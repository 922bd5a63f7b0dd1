// The pipeline's track tools on a real project file: which track a selection is on, the edit
// along it, and the labeller's doubt per scan (objects near the candidate threshold, tracks that
// flip, disagreement with a model set).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/occupancy/labeler_config.hpp"
#include "core/pipeline/labeller_doubt.hpp"
#include "core/pipeline/track_edit.hpp"
#include "core/scan/sequence.hpp"
#include "core/segmentation/point_flags.hpp"
#include "core/store/project.hpp"
#include "core/tracking/track_json.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::pipeline {
namespace {

constexpr std::size_t kPoints = 1000, kScans = 4;

/// A 4-scan automatic set with one track (id 0) on points 100..149 of every scan: moving in
/// scans 0, 1 and 3, static in 2 (two flips); candidate share 0.6 in scan 1 (at the threshold),
/// 1.0 elsewhere.
struct TrackedProject {
  test::TempDir tmp;
  std::unique_ptr<InMemorySequence> sequence;
  std::unique_ptr<store::Project> project;
  std::int64_t auto_set = 0;
  TrackedProject() {
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < kScans; ++i) scans.push_back(test::makeTestScan(kPoints, i));
    sequence = std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(scans));
    sequence->setPath((tmp / "seq").string());
    project = std::make_unique<store::Project>((tmp / "p.dlproj").string(),
                                               store::Project::Mode::CreateOrOpen);
    const auto seq = project->addSequence(*sequence, "");
    const nlohmann::json params = {{"labeler", occupancy::LabelerConfig{}.toJson()}};
    auto_set = project->createLabelSet(seq, store::LabelSetKind::Auto, "auto", "", params.dump());
    tracking::Track track;
    track.id = 0;
    for (std::size_t i = 0; i < kScans; ++i) {
      const bool moving = i != 2;
      Labels labels(kPoints, label::make(label::kStatic));
      std::vector<std::uint8_t> flags(kPoints, 0);
      std::vector<std::int32_t> ids(kPoints, -1);
      for (std::size_t k = 100; k < 150; ++k) {
        ids[k] = 0;
        if (moving) labels[k] = label::make(label::kMoving, 1);
        if (i != 1 || k < 130) flags[k] = segmentation::flag::kCandidate;
      }
      project->storeLabels(auto_set, i, labels);
      project->storeFlags(auto_set, i, flags);
      project->storeTrackPoints(auto_set, i, ids);
      tracking::TrackStep step;
      step.scan = i;
      step.points = 50;
      step.moving = moving;
      track.steps.push_back(step);
    }
    project->storeTracks(auto_set, tracking::toJson({track}, Eigen::Vector3d::Zero()).dump());
  }
};

TEST(TrackTools, AnEditAlongATrackCoversEveryScanItWasFollowedIn) {
  TrackedProject t;
  const auto manual = t.project->createManualSet(t.auto_set, "ann");
  EXPECT_EQ(trackSource(*t.project, manual), t.auto_set);  // the copy uses its parent's tracks
  EXPECT_EQ(trackOfPoints(*t.project, t.auto_set, 2, {101, 102, 900}), 0u);
  EXPECT_FALSE(trackOfPoints(*t.project, t.auto_set, 2, {900, 901}).has_value());
  const auto tracks = loadTracks(*t.project, t.auto_set);
  ASSERT_EQ(tracks.size(), 1u);
  std::vector<std::size_t> scans;
  for (const auto& s : tracks[0].steps) scans.push_back(s.scan);
  // Moving everywhere: only scan 2, where the labeller called it static, changes.
  const auto moving =
      editAlongTrack(*t.project, t.auto_set, manual, 0, scans, label::make(label::kMoving, 1));
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_EQ(moving[0].scan, 2u);
  EXPECT_EQ(moving[0].indices.size(), 50u);
  // Static everywhere: the three scans where it moves.
  const auto still =
      editAlongTrack(*t.project, t.auto_set, manual, 0, scans, label::make(label::kStatic));
  ASSERT_EQ(still.size(), 3u);
  ASSERT_GT(t.project->applyEdits(manual, still, "ann", "track 0"), 0);
  for (std::size_t i = 0; i < kScans; ++i)
    EXPECT_EQ((*t.project->loadLabels(manual, i))[120], label::make(label::kStatic));
}

TEST(TrackTools, DoubtCountsObjectsNearTheThresholdFlipsAndModelDisagreement) {
  TrackedProject t;
  auto doubt = labellerDoubt(*t.project, t.auto_set, std::nullopt);
  ASSERT_EQ(doubt.size(), kScans);
  EXPECT_EQ(doubt[0].near_threshold, 0u);
  EXPECT_EQ(doubt[1].near_threshold, 1u);  // 30 of 50 points candidates: at 0.6
  EXPECT_EQ(doubt[0].flipping, 0u);
  EXPECT_EQ(doubt[1].flipping, 0u);
  EXPECT_EQ(doubt[2].flipping, 1u);  // moving -> static
  EXPECT_EQ(doubt[3].flipping, 1u);  // static -> moving
  EXPECT_FALSE(doubt[0].model_disagreement.has_value());
  // A model set that calls the object moving in scan 2 too, and 100 more points in scan 0.
  const auto model = t.project->createLabelSet(t.project->labelSet(t.auto_set).sequence_id,
                                               store::LabelSetKind::Model, "model", "", "{}");
  for (std::size_t i = 0; i < kScans; ++i) {
    Labels l(kPoints, label::make(label::kStatic));
    for (std::size_t k = 100; k < 150; ++k) l[k] = label::make(label::kMoving);
    if (i == 0)
      for (std::size_t k = 500; k < 600; ++k) l[k] = label::make(label::kMoving);
    t.project->storeLabels(model, i, l);
  }
  doubt = labellerDoubt(*t.project, t.auto_set, model);
  EXPECT_DOUBLE_EQ(*doubt[0].model_disagreement, 0.1);
  EXPECT_DOUBLE_EQ(*doubt[1].model_disagreement, 0.0);
  EXPECT_DOUBLE_EQ(*doubt[2].model_disagreement, 0.05);
  EXPECT_DOUBLE_EQ(doubt[0].score(), 20.0 * 0.1);
  EXPECT_DOUBLE_EQ(doubt[1].score(), 1.0);
  EXPECT_DOUBLE_EQ(doubt[2].score(), 1.0 + 20.0 * 0.05);
}

}  // namespace
}  // namespace dynalabel::pipeline
