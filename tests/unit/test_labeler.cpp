// The labeler end to end on constructed scenes: each case of the paper's method.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "core/common/error.hpp"

#include "core/occupancy/labeler.hpp"
#include "tests/support/synthetic_scenes.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::occupancy {
namespace {
using test::labelAndScore;
using test::SyntheticScene;

LabelerConfig quiet(LabelerConfig c = {}) {
  c.threads = 1;
  return c;
}

TEST(Labeler, WallOccludedThenSeenStaysStatic) {
  // Walking past a box that hides part of a wall: naive ray tracing frees the partially
  // occluded wall voxels and flags the wall when it appears; blocked voxels prevent that.
  SyntheticScene scene;
  scene.addBox({8, 6, 1.5}, {30, 0.3, 3});
  scene.addBox({6, 2.5, 1.0}, {1.5, 1.5, 2.0});
  scene.addBox({14, -4, 1.0}, {0.3, 0.3, 2.0});
  scene.walk({0, 0}, {16, 0});
  const auto seq = scene.simulate(60);
  const auto method = labelAndScore(*seq, quiet());
  const auto naive = labelAndScore(*seq, quiet(LabelerConfig::naiveBaseline()));
  std::cout << "static points flagged candidate: method " << method.false_candidates << ", naive "
            << naive.false_candidates << "; labelled moving: method " << method.false_moving
            << ", naive " << naive.false_moving << " of " << method.static_points << "\n";
  EXPECT_LT(method.falseRate(), 0.001);
  EXPECT_GT(naive.false_candidates, 3 * method.false_candidates + 100);
}

TEST(Labeler, PillarsInFrontOfAWallStayStatic) {
  SyntheticScene scene;
  for (int k = 0; k < 6; ++k) scene.addBox({2.0 + 3.0 * k, 3.0, 1.25}, {0.4, 0.4, 2.5});  // pillars
  scene.addBox({8, 5, 1.5}, {30, 0.3, 3});  // wall behind
  scene.walk({0, 0}, {16, 0});
  const auto seq = scene.simulate(60);
  const auto score = labelAndScore(*seq, quiet());
  EXPECT_LT(score.falseRate(), 0.001);
}

TEST(Labeler, FindsASlowlyMovingBox) {
  // 0.3 m/s: a 0.3 m voxel takes ten scans to cross, longer than the candidate window.
  SyntheticScene scene;
  scene.addMovingBox({4, -3, 0.75}, {4, 3, 0.75}, {0.6, 0.6, 1.5}, 0.3);
  scene.addBox({9, 0, 1.5}, {0.3, 20, 3});
  scene.walk({0, 0}, {1, 0}, 0.0);
  const auto seq = scene.simulate(60);
  // The evidence alone: 0.3 m/s is also the rest rule's bound (0.3 m over +-5 scans), where it
  // takes a fifth of the box's scans for standing.
  LabelerConfig evidence = quiet();
  evidence.track_rest_is_static = false;
  const auto score = labelAndScore(*seq, evidence, 10);
  std::cout << "slow box recall " << score.recall() << ", false rate " << score.falseRate() << "\n";
  EXPECT_GT(score.recall(), 0.8);
  EXPECT_LT(score.falseRate(), 0.001);
}

TEST(Labeler, FindsABoxLiftedAlongItsOwnSides) {
  // Lifted at 0.8 m/s, a 1.2 m box's side faces stay in the same voxels for 15 scans, three
  // times the candidate window, and only its top and bottom rows change voxels. At the top of
  // its travel the box rises above the wall behind it, into voxels never seen free (sky): its
  // candidate ratio drops there, and the paper's hold, which needs the previous scan's
  // detection, cannot pick it up again.
  SyntheticScene scene;
  scene.addMovingBox({5, 0, 1.0}, {5, 0, 3.4}, {1.2, 1.2, 1.2}, 0.8);
  scene.addBox({9, 0, 1.8}, {0.3, 20, 3.6});
  scene.walk({0, 0}, {1, 0}, 0.0);
  const auto seq = scene.simulate(60);
  // The rule alone (off by default; tracks, off here, follow such a box too).
  LabelerConfig window_only = quiet();
  window_only.tracks = false;
  LabelerConfig with_hold = window_only;
  with_hold.hold_continuously_occupied = true;
  const auto held = labelAndScore(*seq, with_hold, 5);
  const auto window = labelAndScore(*seq, window_only, 5);
  std::cout << "lifted box recall " << held.recall() << " (window only " << window.recall()
            << "), false rate " << held.falseRate() << "\n";
  EXPECT_GT(held.recall(), 0.8);
  EXPECT_GT(held.recall(), window.recall() + 0.1);
  EXPECT_LT(held.falseRate(), 0.001);
}

TEST(Labeler, FreeSpacePassFindsAnObjectMovingAwayAlongTheBeam) {
  // Moving away along the beam, the box only ever enters space it hid itself: one pass has no
  // knowledge that this space was free, the free-space pass learns it from later scans.
  SyntheticScene scene;
  scene.addMovingBox({3, 0, 0.75}, {18, 0, 0.75}, {0.8, 0.8, 1.5}, 1.5);
  scene.addBox({25, 0, 2.0}, {0.3, 30, 4});
  scene.walk({0, 0}, {1, 0}, 0.0);
  const auto seq = scene.simulate(80);
  LabelerConfig one_pass = quiet();
  one_pass.two_passes = false;
  const auto two = labelAndScore(*seq, quiet(), 5);
  const auto one = labelAndScore(*seq, one_pass, 5);
  std::cout << "moving away: recall two passes " << two.recall() << ", one pass " << one.recall()
            << "\n";
  EXPECT_GT(two.recall(), 0.8);
  EXPECT_LT(one.recall(), 0.5 * two.recall());
}

TEST(Labeler, IsDeterministicAcrossThreadCounts) {
  SyntheticScene scene;
  scene.addMovingBox({4, -3, 0.75}, {4, 3, 0.75}, {0.6, 0.6, 1.5}, 1.2);
  scene.addBox({8, 0, 1.5}, {0.3, 20, 3});
  scene.walk({0, 0}, {5, 0});
  const auto seq = scene.simulate(20);
  std::vector<Labels> a, b;
  LabelerConfig one = quiet(), two = quiet();
  two.threads = 3;
  Labeler(*seq, one).run({}, [&](LabeledScan&& s) { a.push_back(s.labels); });
  Labeler(*seq, two).run({}, [&](LabeledScan&& s) { b.push_back(s.labels); });
  EXPECT_EQ(a, b);
  std::size_t moving = 0;
  for (const auto& l : a)
    for (Label x : l) moving += label::isMoving(x);
  EXPECT_GT(moving, 100u);
}

TEST(Labeler, ReportsProgressPerPassAndStopsWhenCancelled) {
  SyntheticScene scene;
  scene.addBox({8, 0, 1.5}, {0.3, 20, 3});
  const auto seq = scene.simulate(12);
  jobs::CancelToken cancel;
  std::vector<jobs::Progress> seen;
  jobs::JobContext context(
      [&](const jobs::Progress& p) {
        seen.push_back(p);
        if (p.stage == "point occupancy pass" && p.done == 4) cancel.cancel();
      },
      cancel);
  std::size_t written = 0;
  EXPECT_THROW(Labeler(*seq, quiet()).run(context, [&](LabeledScan&&) { ++written; }), Cancelled);
  EXPECT_EQ(written, 4u);
  ASSERT_GE(seen.size(), 16u);
  EXPECT_EQ(seen.front().stage, "free space pass");
  EXPECT_EQ(seen[11].stage, "free space pass");
  EXPECT_EQ(seen[11].done, 12u);
  EXPECT_EQ(seen[12].stage, "point occupancy pass");
}

class NoPoses : public InMemorySequence {
 public:
  using InMemorySequence::InMemorySequence;
  const SequenceInfo& info() const override {
    info_ = InMemorySequence::info();
    info_.has_poses = false;
    return info_;
  }
  mutable SequenceInfo info_;
};

TEST(Labeler, RefusesASequenceWithoutPoses) {
  SyntheticScene scene;
  const auto seq = scene.simulate(2);
  NoPoses no_poses(SensorModel::os1_64(), {seq->readScan(0), seq->readScan(1)});
  EXPECT_THROW(Labeler(no_poses, quiet()).run({}, [](LabeledScan&&) {}), Error);
}

TEST(LabelerConfig, LoadsYamlAndJsonAndRejectsTyposAndBadValues) {
  test::TempDir tmp;
  test::writeText(tmp / "c.yaml", "voxel_size_m: 0.25\ntwo_passes: false\nmin_cluster_points: 7\n");
  const auto c = LabelerConfig::fromFile((tmp / "c.yaml").string());
  EXPECT_DOUBLE_EQ(c.voxel_size_m, 0.25);
  EXPECT_FALSE(c.two_passes);
  EXPECT_EQ(c.min_cluster_points, 7);
  EXPECT_DOUBLE_EQ(c.min_candidate_ratio, 0.6);  // defaults stay
  test::writeText(tmp / "c.json", c.toJson().dump());
  const auto back = LabelerConfig::fromFile((tmp / "c.json").string());
  EXPECT_EQ(back.toJson(), c.toJson());
  test::writeText(tmp / "typo.yaml", "voxel_sise_m: 0.2\n");
  EXPECT_THROW(LabelerConfig::fromFile((tmp / "typo.yaml").string()), Error);
  test::writeText(tmp / "bad.yaml", "voxel_size_m: -1\n");
  EXPECT_THROW(LabelerConfig::fromFile((tmp / "bad.yaml").string()), Error);
  test::writeText(tmp / "type.yaml", "two_passes: maybe\n");
  EXPECT_THROW(LabelerConfig::fromFile((tmp / "type.yaml").string()), Error);
  EXPECT_THROW(LabelerConfig::fromFile((tmp / "missing.yaml").string()), Error);
}

}  // namespace
}  // namespace dynalabel::occupancy
