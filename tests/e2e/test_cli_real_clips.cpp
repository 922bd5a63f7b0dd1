// The automatic labels on real recordings dynalabel did not make: the SemanticKITTI clips 04
// (highway, 13 m/s) and 07 (town, slow) in ../shared/data, 10 scans each, with the official
// moving labels. A one-second clip limits what occupancy can see: an object that moves less
// than a metre shows no motion to any method, so the score counts the moving objects whose
// centroid travels at least 1 m within the clip (`eval --min-travel 1`); SemanticKITTI scores
// every range, the labeller looks out to 50 m on a car, so the score covers 0-50 m.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/label_folder.hpp"
#include "core/scan/sequence.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test::runJson;

struct Clip {
  const char* name;
  double min_pooled_iou;
};

void PrintTo(const Clip& c, std::ostream* os) {
  *os << "clip " << c.name;
}

class RealClip : public ::testing::TestWithParam<Clip> {
 protected:
  void SetUp() override {
    clip_ = test::sharedData(std::string("semantickitti-clips/sequences/") + GetParam().name);
    DYNALABEL_NEED_SHARED_DATA(clip_);
  }
  fs::path clip_;
  test::TempDir tmp_;
};

TEST_P(RealClip, VisibleMoversAreLabelledOutToFiftyMetres) {
  const std::string out = (tmp_ / "labels").string();
  const json label = runJson({"label", clip_.string(), "--out", out, "--json"});
  EXPECT_DOUBLE_EQ(label["labeler"]["beyond_paper"]["max_range_m"].get<double>(), 50.0);
  const json eval = runJson({"eval", "--pred", out, "--gt", clip_.string(), "--min-range", "0",
                             "--max-range", "50", "--min-travel", "1", "--json"});
  std::cout << "clip " << GetParam().name << ": pooled moving IoU " << eval["pooled_iou"]
            << " (precision " << eval["pooled_precision"] << ", recall " << eval["pooled_recall"]
            << "), " << label["tracked_points"] << " of " << label["dynamic_points"]
            << " moving points found through tracks\n";
  EXPECT_GE(eval["pooled_iou"].get<double>(), GetParam().min_pooled_iou);
}

TEST_P(RealClip, PointsBeyondTheLabelledRangeAreUnlabeledNotStatic) {
  const std::string out = (tmp_ / "labels").string();
  runJson({"label", clip_.string(), "--out", out, "--json"});
  const auto sequence = openSequence(clip_.string());
  const io::LabelFolder labels(out);
  const Scan scan = sequence->readScan(0);
  const Labels l = labels.read(0, scan.size());
  std::size_t far = 0, far_unlabeled = 0, near_unlabeled = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const float r = scan.range(i);
    const bool unlabeled = label::classOf(l[i]) == label::kUnlabeled;
    if (r > 51.0f) {
      ++far;
      far_unlabeled += unlabeled;
    } else if (r > 1.0f && r < 49.0f) {
      near_unlabeled += unlabeled;
    }
  }
  EXPECT_GT(far, 100u);  // a highway and a town: some returns beyond 50 m
  EXPECT_EQ(far_unlabeled, far);
  EXPECT_EQ(near_unlabeled, 0u);
}

TEST_P(RealClip, LoamDriftsLessThanTwoPercentFromAStandingOrAFastStart) {
  // Clip 04 starts at 13 m/s: the first step (1.25 m) has no velocity to start from.
  const std::string trajectory = (tmp_ / "loam.txt").string();
  runJson({"odometry", clip_.string(), "--out", trajectory, "--json"});
  const json errors = runJson({"traj-eval", "--est", trajectory, "--gt", clip_.string(),
                               "--segments", "1,2,3,4,5", "--json"});
  std::cout << "clip " << GetParam().name << ": LOAM " << errors["mean_translation_percent"]
            << " % over 1-5 m segments, ATE " << errors["ate_rmse_m"] << " m\n";
  EXPECT_LE(errors["mean_translation_percent"].get<double>(), 2.0);
}

TEST_P(RealClip, TheComparingStarterFindsMoreWithItsResidualsAlongRefinedPoses) {
  // The clips' poses are off by about a centimetre from scan to scan, which the residuals feel
  // on the static scene as motion; refined by ICP first, fewer parked cars and walls are flagged.
  const std::string project = (tmp_ / "p.dlproj").string();
  const json imported = runJson(
      {"import", clip_.string(), "--project", project, "--labels-as", "ground_truth", "--json"});
  auto iouWith = [&](const std::string& refine) {
    const json inferred = runJson({"infer", "--project", project, "--sequence",
                                   std::to_string(imported["sequence_id"].get<std::int64_t>()),
                                   "--refine-poses", refine, "--json"});
    const json eval =
        runJson({"eval", "--project", project, "--pred-set",
                 std::to_string(inferred["label_set_id"].get<std::int64_t>()), "--gt-set",
                 std::to_string(imported["label_set_id"].get<std::int64_t>()), "--json"});
    std::cout << "clip " << GetParam().name << ", poses " << refine << ": IoU " << eval["mean_iou"]
              << " (precision " << eval["mean_precision"] << ", recall " << eval["mean_recall"]
              << ")\n";
    return eval["mean_iou"].get<double>();
  };
  const double as_given = iouWith("never");
  EXPECT_GT(iouWith("always"), as_given + 0.01);
}

INSTANTIATE_TEST_SUITE_P(SemanticKitti, RealClip,
                         ::testing::Values(Clip{"04", 0.85}, Clip{"07", 0.85}),
                         [](const auto& clip) { return std::string("clip") + clip.param.name; });

}  // namespace
}  // namespace dynalabel
