// The automatic labels on real recordings dynalabel did not make: the SemanticKITTI clips 04
// (highway, 13 m/s) and 07 (town, slow) in ../shared/data, 10 scans each, with the official
// moving labels. A one-second clip limits what occupancy can see: an object that moves less
// than a metre shows no motion to any method, so the score counts the moving objects whose
// centroid travels at least 1 m within the clip (`eval --min-travel 1`); SemanticKITTI scores
// every range, the labeller looks out to 50 m on a car, so the score covers 0-50 m.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  /// The clip at `path` in the project of tmp_, its labels imported as ground truth.
  json importWithTruth(const fs::path& path, const std::string& location) {
    return runJson({"import", path.string(), "--project", project(), "--location", location,
                    "--labels-as", "ground_truth", "--json"});
  }
  struct Inferred {
    json run;
    double iou;  ///< eval's mean IoU against the imported truth
  };
  /// `infer` with `options` on the sequence of `imported`, scored (and printed as `what`).
  Inferred inferAndScore(const json& imported, const std::vector<std::string>& options,
                         const std::string& what) {
    std::vector<std::string> args = {"infer",
                                     "--project",
                                     project(),
                                     "--sequence",
                                     std::to_string(imported["sequence_id"].get<std::int64_t>()),
                                     "--json"};
    args.insert(args.end(), options.begin(), options.end());
    Inferred inferred{runJson(args), 0.0};
    const json eval =
        runJson({"eval", "--project", project(), "--pred-set",
                 std::to_string(inferred.run["label_set_id"].get<std::int64_t>()), "--gt-set",
                 std::to_string(imported["label_set_id"].get<std::int64_t>()), "--json"});
    std::cout << "clip " << GetParam().name << ", " << what << ": IoU " << eval["mean_iou"]
              << " (precision " << eval["mean_precision"] << ", recall " << eval["mean_recall"]
              << ")\n";
    inferred.iou = eval["mean_iou"].get<double>();
    return inferred;
  }
  std::string project() const { return (tmp_ / "p.dlproj").string(); }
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

/// A copy of `clip` whose poses are shifted sideways by +-`metres`, alternately from scan to
/// scan: a recorder's poses that disagree with its scans.
fs::path withJitteredPoses(const fs::path& clip, const fs::path& out, double metres) {
  fs::copy(clip, out, fs::copy_options::recursive);
  std::ifstream in(clip / "poses.txt");
  std::ostringstream jittered;
  std::string line;
  for (int k = 0; std::getline(in, line); ++k) {
    std::istringstream row(line);
    std::vector<double> m(12);
    for (double& v : m) row >> v;
    m[3] += (k % 2 == 0 ? metres : -metres);  // the camera frame's x: to the car's side
    for (int i = 0; i < 12; ++i) jittered << (i ? " " : "") << m[i];
    jittered << "\n";
  }
  test::writeText(out / "poses.txt", jittered.str());
  return out;
}

TEST_P(RealClip, TheComparingStarterTakesThePosesAsGivenAndRefinesThemWhereTheyAreOff) {
  // The clips' poses agree with their scans to about a centimetre, which the residuals by the
  // span tolerate: infer checks them (auto) and keeps them. Poses 15 cm off from scan to scan
  // make the static scene look moving; those infer finds off and refines by ICP.
  const json given = importWithTruth(clip_, "given");
  const Inferred as_given = inferAndScore(given, {}, "poses as given");
  EXPECT_FALSE(as_given.run["poses_refined"].get<bool>()) << as_given.run["pose_summary"];
  // Moving objects found on a real street (the scan-alone starter is near trivial there).
  EXPECT_GT(as_given.iou, 0.7);

  const json off = importWithTruth(withJitteredPoses(clip_, tmp_ / "jittered", 0.15), "jittered");
  const Inferred refined = inferAndScore(off, {}, "poses 15 cm off, refined");
  EXPECT_TRUE(refined.run["poses_refined"].get<bool>()) << refined.run["pose_summary"];
  EXPECT_GT(refined.iou,
            inferAndScore(off, {"--refine-poses", "never"}, "poses 15 cm off, as given").iou + 0.1);
}

TEST_P(RealClip, TheComparingStarterFusedForwardsFindsMoreThanScanByScan) {
  // As a sensor running live: each scan fused with the scans before it only.
  const json imported = importWithTruth(clip_, "given");
  const double alone = inferAndScore(imported, {"--no-temporal-fusion"}, "scan by scan").iou;
  EXPECT_GT(inferAndScore(imported, {"--fuse-forward-only"}, "fused forwards").iou, alone + 0.02);
}

INSTANTIATE_TEST_SUITE_P(SemanticKitti, RealClip,
                         ::testing::Values(Clip{"04", 0.85}, Clip{"07", 0.85}),
                         [](const auto& clip) { return std::string("clip") + clip.param.name; });

}  // namespace
}  // namespace dynalabel
