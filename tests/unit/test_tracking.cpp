// Object tracks in the labeller: the occupancy evidence validates objects scan by scan; tracks
// follow them into the scans where the evidence missed them, and label them only where they move.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/occupancy/labeler.hpp"
#include "core/segmentation/point_flags.hpp"
#include "core/tracking/track_json.hpp"
#include "core/tracking/tracker.hpp"
#include "tests/support/synthetic_scenes.hpp"

namespace dynalabel {
namespace {
using occupancy::LabelerConfig;
using test::labelAndScore;
using test::SyntheticScene;

/// Tracks on or off, and the rest rule off: what tracks alone add.
LabelerConfig withTracks(bool on) {
  LabelerConfig c;
  c.threads = 1;
  c.tracks = on;
  c.track_rest_is_static = false;
  return c;
}

/// A walker going straight away from a sensor standing still, a wall far behind: the voxels
/// ahead of them are hidden by their own body until they step in, so the occupancy evidence
/// sees them only at the start of a short clip (the pedestrian of SemanticKITTI clip 07).
SyntheticScene walkerGoingAway(double speed = 1.1) {
  SyntheticScene scene;
  scene.addBox({22, 0, 2.0}, {0.3, 30, 4});
  scene.addWalker({{{6.0, 0.3}, 0.0}, {{16.0, 0.3}, 0.0}}, speed);
  return scene;
}

/// Stands for 2 s, then walks off across the view at 1 m/s.
SyntheticScene starterScene() {
  SyntheticScene scene;
  scene.addBox({12, 0, 2.0}, {0.3, 30, 4});
  scene.addWalker({{{5.0, -2.0}, 2.0}, {{5.0, 4.0}, 0.0}}, 1.0);
  return scene;
}

/// Walks for 2 s, then stands (for the rest of the clip).
SyntheticScene stopperScene() {
  SyntheticScene scene;
  scene.addBox({14, 0, 2.0}, {0.3, 30, 4});
  scene.addWalker({{{4.0, -3.0}, 0.0}, {{4.0, -0.6}, 10.0}}, 1.2);
  return scene;
}

/// Two people stand 0.55 m apart for 2.5 s, then walk off together. In a simulated hall crowd, a
/// pair like them split and merged from scan to scan, and their tracks' centroids jumped.
SyntheticScene standingPairScene() {
  SyntheticScene scene;
  scene.addBox({14, 0, 2.0}, {0.3, 30, 4});
  for (const double x : {7.0, 7.55}) scene.addWalker({{{x, -2.0}, 2.5}, {{x, 4.0}, 0.0}}, 1.0);
  return scene;
}

TEST(Tracks, FollowAWalkerGoingAwayAlongTheBeamsThroughAShortClip) {
  const auto seq = walkerGoingAway().simulate(12);
  const auto paper = labelAndScore(*seq, withTracks(false));
  const auto tracked = labelAndScore(*seq, withTracks(true));
  std::cout << "walker going away: recall " << paper.recall() << " without tracks, "
            << tracked.recall() << " with; false rate " << tracked.falseRate() << "\n";
  EXPECT_GT(tracked.recall(), paper.recall() + 0.2) << "the evidence alone misses most scans";
  EXPECT_GT(tracked.recall(), 0.9);
  EXPECT_LT(tracked.falseRate(), 0.001);
}

TEST(Tracks, AddNoMovingLabelsOnceTheWalkerStands) {
  // Walks for 2 s, then stands for 3 s: what tracks add in the standing phase is their error.
  const auto seq = stopperScene().simulate(50);
  const auto paper = labelAndScore(*seq, withTracks(false), 30);
  const auto tracked = labelAndScore(*seq, withTracks(true), 30);
  std::cout << "standing phase, points labelled moving: " << paper.false_moving
            << " without tracks, " << tracked.false_moving << " with\n";
  EXPECT_LE(tracked.false_moving, paper.false_moving + 20);
}

TEST(Tracks, FindAStarterBeforeTheEvidenceAlone) {
  // Stands for 1 s, then walks off slowly (0.5 m/s) across the view: tracks reach back from
  // the first validations and forwards through the scans the window loses.
  SyntheticScene scene;
  scene.addBox({12, 0, 2.0}, {0.3, 30, 4});
  scene.addWalker({{{5.0, -2.0}, 1.0}, {{5.0, 3.0}, 0.0}}, 0.5);
  const auto seq = scene.simulate(30);
  const auto paper = labelAndScore(*seq, withTracks(false));
  const auto tracked = labelAndScore(*seq, withTracks(true));
  std::cout << "starter: recall " << paper.recall() << " without tracks, " << tracked.recall()
            << " with; false rate " << paper.falseRate() << " / " << tracked.falseRate() << "\n";
  EXPECT_GT(tracked.recall(), paper.recall() + 0.05);
  EXPECT_LE(tracked.falseRate(), paper.falseRate() + 0.0005);
}

TEST(Tracks, DoNotCarryAwayThePeopleAWalkerPasses) {
  // A slow walker (0.6 m/s) goes away along the beams between people who stand, 0.25 m from
  // their sides: the walker's track must keep to the walker, whom the evidence sees only at first.
  SyntheticScene scene = walkerGoingAway(0.6);
  for (const double x : {8.0, 10.5, 13.0})
    scene.addWalker({{{x, x == 10.5 ? -0.3 : 0.9}, 100.0}, {{x, 3.0}, 0.0}}, 1.0);
  const auto seq = scene.simulate(40);
  const auto paper = labelAndScore(*seq, withTracks(false));
  const auto tracked = labelAndScore(*seq, withTracks(true));
  std::cout << "walker passing people who stand: recall " << paper.recall() << " without tracks, "
            << tracked.recall() << " with; static points labelled moving " << paper.false_moving
            << " / " << tracked.false_moving << "\n";
  EXPECT_GT(tracked.recall(), paper.recall() + 0.2);
  EXPECT_LE(tracked.false_moving, paper.false_moving + 100);
}

/// Labels `scene` with tracks, without and with the rest rule: while a person stands where the
/// occupancy evidence sees free space before or after, it validates them, their track does not.
/// `fewer_by`: how many times fewer standing points the rule leaves moving.
void expectTheStandingPhaseStaticAtRest(const SyntheticScene& scene, const char* what,
                                        std::size_t fewer_by) {
  const auto seq = scene.simulate(50);
  LabelerConfig rest = withTracks(true);
  rest.track_rest_is_static = true;
  const auto tracked = labelAndScore(*seq, withTracks(true));
  const auto at_rest = labelAndScore(*seq, rest);
  std::cout << what << ": standing points labelled moving " << tracked.false_moving << ", "
            << at_rest.false_moving << " at rest; recall " << tracked.recall() << ", "
            << at_rest.recall() << "\n";
  EXPECT_GT(tracked.false_moving, 2000u) << what;  // the evidence alone calls them moving
  EXPECT_LT(at_rest.false_moving, tracked.false_moving / fewer_by) << what;
  EXPECT_GT(at_rest.recall(), tracked.recall() - 0.02) << what;  // walking is still moving
}

TEST(Tracks, AtRestAStarterAndAWalkerWhoStopsAreStaticWhileTheyStand) {
  // Next to the start, the window holds steps that walk: those standing scans stay moving.
  expectTheStandingPhaseStaticAtRest(starterScene(), "starter", 5);
  expectTheStandingPhaseStaticAtRest(stopperScene(), "walker who stops", 10);
}

TEST(Tracks, AtRestTwoWhoStandSideBySideAreStaticWhileTheyStand) {
  // Their centroids' spread over the window said moving for 12 % of the standing points.
  expectTheStandingPhaseStaticAtRest(standingPairScene(), "two who stand side by side", 10);
}

TEST(Tracks, PointsAtRestAreFlaggedCountedAndTheirStepsReadBack) {
  const auto seq = starterScene().simulate(30);
  LabelerConfig rest = withTracks(true);
  rest.track_rest_is_static = true;
  occupancy::Labeler labeler(*seq, rest);
  std::size_t flagged = 0, flagged_moving = 0;
  const auto stats = labeler.run({}, [&](occupancy::LabeledScan&& s) {
    for (std::size_t i = 0; i < s.labels.size(); ++i) {
      if (!(s.flags[i] & segmentation::flag::kAtRest)) continue;
      ++flagged;
      flagged_moving += label::isMoving(s.labels[i]) ? 1 : 0;
    }
  });
  EXPECT_GT(flagged, 500u);
  EXPECT_EQ(flagged_moving, 0u);  // at rest is static
  EXPECT_EQ(stats.at_rest_points, flagged);
  std::size_t steps_at_rest = 0;
  for (const auto& t : stats.tracks)
    for (const auto& step : t.steps) {
      steps_at_rest += step.at_rest;
      EXPECT_FALSE(step.at_rest && step.moving);
    }
  EXPECT_GT(steps_at_rest, 5u);
  const auto back =
      tracking::tracksFromJson(tracking::toJson(stats.tracks, stats.grid_offset), "t");
  std::size_t back_at_rest = 0;
  for (const auto& t : back)
    for (const auto& step : t.steps) back_at_rest += step.at_rest;
  EXPECT_EQ(back_at_rest, steps_at_rest);
}

TEST(Tracks, MovingPointsCarryTheirTrackAsInstanceAcrossScans) {
  const auto seq = walkerGoingAway().simulate(12);
  occupancy::Labeler labeler(*seq, withTracks(true));
  std::vector<std::uint16_t> main_instance;  // per scan, the instance most moving points carry
  const auto stats = labeler.run({}, [&](occupancy::LabeledScan&& s) {
    std::map<std::uint16_t, std::size_t> count;
    for (const Label l : s.labels)
      if (label::isMoving(l)) ++count[label::instanceOf(l)];
    ASSERT_FALSE(count.empty()) << "scan " << s.index;
    main_instance.push_back(std::max_element(count.begin(), count.end(), [](auto& a, auto& b) {
                              return a.second < b.second;
                            })->first);
  });
  // The walker keeps one instance id from the first scan to the last.
  ASSERT_EQ(main_instance.size(), 12u);
  EXPECT_TRUE(std::all_of(main_instance.begin(), main_instance.end(),
                          [&](std::uint16_t i) { return i == main_instance.front(); }));
  const auto& walker = stats.tracks.at(main_instance.front() - 1u);
  EXPECT_EQ(walker.steps.size(), 12u);
  EXPECT_GE(walker.validated_scans, 2);
  // The JSON the CLI writes reads back the same.
  const auto back =
      tracking::tracksFromJson(tracking::toJson(stats.tracks, stats.grid_offset), "t");
  ASSERT_EQ(back.size(), stats.tracks.size());
  EXPECT_EQ(back[walker.id].steps.size(), walker.steps.size());
  EXPECT_NEAR(back[walker.id].steps[3].position.x(),
              walker.steps[3].position.x() + static_cast<float>(stats.grid_offset.x()), 1e-3);
}

TEST(Tracks, BadInputIsRefused) {
  tracking::TrackerConfig config;
  config.motion_window_scans = config.window_scans + 1;
  EXPECT_THROW(tracking::Tracker{config}, Error);
  EXPECT_THROW(tracking::tracksFromJson(nlohmann::json::parse(R"([{"id": 1}])"), "t.json"), Error);
  LabelerConfig c;
  c.track_window_scans = 0;
  EXPECT_THROW(c.validate("test"), Error);
}

}  // namespace
}  // namespace dynalabel
