// The starter model that ships with dynalabel (models/starter-tiny.pt, the output of
// scripts/train-starter-model): small, found by `infer` without --model, better than the trivial
// predictor on a simulated sequence its recipe never saw, and a start for fine-tuning.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
using nlohmann::json;
using test::runJson;

TEST(StarterModel, ShipsSmallAndBeatsTheTrivialPredictorOnANewSequence) {
  const std::filesystem::path file =
      std::filesystem::path(DYNALABEL_SOURCE_DIR) / "models" / "starter-tiny.pt";
  ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
  EXPECT_LE(std::filesystem::file_size(file), 5u << 20) << "at most 5 MiB";

  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  // A seed and a scenario configuration the recipe does not use (taller people, faster walkers).
  runJson({"simulate", "--out", (tmp / "new").string(), "--scenario", "crowd", "--scans", "8",
           "--seed", "907", "--person-height", "1.7:2.0", "--walker-speed", "1.2:1.8", "--json"});
  const json imported = runJson({"import", (tmp / "new").string(), "--project", project,
                                 "--labels-as", "ground_truth", "--json"});
  const json inferred =
      runJson({"infer", "--project", project, "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--json"});
  const json eval =
      runJson({"eval", "--project", project, "--pred-set",
               std::to_string(inferred["label_set_id"].get<std::int64_t>()), "--gt-set",
               std::to_string(imported["label_set_id"].get<std::int64_t>()), "--json"});
  const auto& pooled = eval["pooled"];
  const double moving = pooled["tp"].get<double>() + pooled["fn"].get<double>();
  const double scored = moving + pooled["fp"].get<double>() + pooled["tn"].get<double>();
  const double trivial = moving / scored;  // IoU of calling every point moving
  std::cout << "starter model on a new crowd: IoU " << eval["pooled_iou"] << " (precision "
            << eval["pooled_precision"] << ", recall " << eval["pooled_recall"] << "), trivial "
            << trivial << "\n";
  EXPECT_GT(eval["pooled_iou"].get<double>(), 3.0 * trivial);

  // Fine-tuning starts from it by name.
  const json tuned = runJson({"train", "--project", project, "--train-sets",
                              std::to_string(imported["label_set_id"].get<std::int64_t>()),
                              "--variant", "tiny", "--epochs", "1", "--init-from", "starter",
                              "--out", (tmp / "tuned.pt").string(), "--json"});
  EXPECT_EQ(tuned["epochs"].size(), 1u);
}

}  // namespace
}  // namespace dynalabel
