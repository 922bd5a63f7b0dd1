// `infer` fuses each point's moving probability with its place's in the scans before, along
// the sequence's poses (learning/temporal_fusion.hpp): on a sequence the starter's recipe never
// saw it flags fewer static points and scores a higher IoU than the same model scan by scan,
// higher still fused in both directions than forwards only, and a sequence without poses is
// labelled scan by scan.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
using nlohmann::json;
using test::runJson;

TEST(InferTemporalFusion, InferFusesAlongThePosesAndScoresHigherThanScanByScan) {
  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  // A hall of slower walkers, a seed and configuration the recipe does not use.
  runJson({"simulate", "--out", (tmp / "hall").string(), "--scenario", "hall", "--scans", "16",
           "--seed", "936", "--walker-speed", "0.5:1.0", "--json"});
  const json imported = runJson({"import", (tmp / "hall").string(), "--project", project,
                                 "--labels-as", "ground_truth", "--json"});
  const std::string sequence = std::to_string(imported["sequence_id"].get<std::int64_t>());
  auto scored = [&](const json& inferred) {
    return runJson({"eval", "--project", project, "--pred-set",
                    std::to_string(inferred["label_set_id"].get<std::int64_t>()), "--gt-set",
                    std::to_string(imported["label_set_id"].get<std::int64_t>()), "--json"});
  };
  const json fused = runJson({"infer", "--project", project, "--sequence", sequence, "--json"});
  const json alone = runJson(
      {"infer", "--project", project, "--sequence", sequence, "--no-temporal-fusion", "--json"});
  EXPECT_TRUE(fused["temporal_fusion"].get<bool>());
  EXPECT_FALSE(alone["temporal_fusion"].get<bool>());
  const json f = scored(fused), a = scored(alone);
  std::cout << "fused over time: IoU " << f["mean_iou"] << " (precision " << f["mean_precision"]
            << "), scan by scan: " << a["mean_iou"] << " (" << a["mean_precision"] << ")\n";
  EXPECT_GT(f["mean_precision"].get<double>(), a["mean_precision"].get<double>());
  EXPECT_GT(f["mean_iou"].get<double>(), a["mean_iou"].get<double>());

  // Offline both directions are fused; forwards only, a scan has only the scans before it, and
  // the first scans have hardly any.
  const json forwards = runJson(
      {"infer", "--project", project, "--sequence", sequence, "--fuse-forward-only", "--json"});
  EXPECT_TRUE(fused["fused_both_directions"].get<bool>());
  EXPECT_FALSE(forwards["fused_both_directions"].get<bool>());
  EXPECT_TRUE(forwards["temporal_fusion"].get<bool>());
  const json w = scored(forwards);
  std::cout << "fused forwards only: IoU " << w["mean_iou"] << " (recall " << w["mean_recall"]
            << "), both directions: " << f["mean_iou"] << " (" << f["mean_recall"] << ")\n";
  EXPECT_GT(f["mean_iou"].get<double>(), w["mean_iou"].get<double>());
  EXPECT_GT(w["mean_iou"].get<double>(), a["mean_iou"].get<double>());

  // Without poses there is no place to fuse at: the starter that sees each scan alone runs.
  std::filesystem::copy(tmp / "hall", tmp / "unposed", std::filesystem::copy_options::recursive);
  std::filesystem::remove(tmp / "unposed" / "sequences" / "00" / "poses.txt");
  const json unposed = runJson({"import", (tmp / "unposed").string(), "--project", project,
                                "--location", "unposed", "--labels-as", "ground_truth", "--json"});
  const json plain =
      runJson({"infer", "--project", project, "--sequence",
               std::to_string(unposed["sequence_id"].get<std::int64_t>()), "--json"});
  EXPECT_FALSE(plain["temporal_fusion"].get<bool>());
  EXPECT_FALSE(plain["fused_both_directions"].get<bool>());
  EXPECT_EQ(plain["scans"].get<int>(), 16);
}

}  // namespace
}  // namespace dynalabel
