// The starter models that ship with dynalabel (models/starter-tiny.pt and, comparing each scan
// with earlier ones, models/starter-tiny-compare.pt, the outputs of scripts/train-starter-model):
// small, found by `infer` without --model (the comparing one where the sequence has poses),
// better than the trivial predictor on a simulated sequence their recipe never saw, and a start
// for fine-tuning that keeps their input encoding.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/learning/model_file.hpp"
#include "core/occupancy/labeler_config.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
using nlohmann::json;
using test::runJson;

// The recipe labels with models/starter-labeler.json, the labeller the shipped weights learnt
// from: today's defaults less the rules that came after them. A rule added to the defaults must
// be added there too (off), or the recipe would no longer make the shipped weights.
TEST(StarterModel, ItsRecipeLabelsWithTheLabellerItsWeightsWereMadeWith) {
  const auto pinned =
      occupancy::LabelerConfig::fromFile(DYNALABEL_SOURCE_DIR "/models/starter-labeler.json");
  occupancy::LabelerConfig then;
  then.ground_growth_keeps_to_plane = false;
  then.validation_skips_ground_blocked = false;
  then.track_rest_is_static = false;  // on by default since, off when the weights were made
  then.free_space_hits_per_free = 0;
  EXPECT_EQ(pinned.toJson(), then.toJson());
}

TEST(StarterModel, ShipsSmallAndBeatsTheTrivialPredictorOnANewSequence) {
  for (const char* name : {"starter-tiny.pt", "starter-tiny-compare.pt"}) {
    const std::filesystem::path file =
        std::filesystem::path(DYNALABEL_SOURCE_DIR) / "models" / name;
    ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
    EXPECT_LE(std::filesystem::file_size(file), 5u << 20) << "at most 5 MiB";
  }

  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  // A seed and a scenario configuration the recipe does not use (taller people, faster walkers).
  runJson({"simulate", "--out", (tmp / "new").string(), "--scenario", "crowd", "--scans", "8",
           "--seed", "907", "--person-height", "1.7:2.0", "--walker-speed", "1.2:1.8", "--json"});
  const json imported = runJson({"import", (tmp / "new").string(), "--project", project,
                                 "--labels-as", "ground_truth", "--json"});
  // The same scans without their poses: only the starter that sees each scan alone runs there.
  std::filesystem::copy(tmp / "new", tmp / "unposed", std::filesystem::copy_options::recursive);
  std::filesystem::remove(tmp / "unposed" / "sequences" / "00" / "poses.txt");
  const json unposed = runJson({"import", (tmp / "unposed").string(), "--project", project,
                                "--location", "unposed", "--labels-as", "ground_truth", "--json"});
  auto starterOn = [&](const json& sequence, const std::string& expected_file) {
    const json inferred =
        runJson({"infer", "--project", project, "--sequence",
                 std::to_string(sequence["sequence_id"].get<std::int64_t>()), "--json"});
    EXPECT_EQ(std::filesystem::path(inferred["model"].get<std::string>()).filename(),
              expected_file);
    const json eval =
        runJson({"eval", "--project", project, "--pred-set",
                 std::to_string(inferred["label_set_id"].get<std::int64_t>()), "--gt-set",
                 std::to_string(sequence["label_set_id"].get<std::int64_t>()), "--json"});
    const auto& pooled = eval["pooled"];
    const double moving = pooled["tp"].get<double>() + pooled["fn"].get<double>();
    const double scored = moving + pooled["fp"].get<double>() + pooled["tn"].get<double>();
    const double trivial = moving / scored;  // IoU of calling every point moving
    std::cout << expected_file << " on a new crowd: IoU " << eval["pooled_iou"] << " (precision "
              << eval["pooled_precision"] << ", recall " << eval["pooled_recall"] << "), trivial "
              << trivial << "\n";
    EXPECT_GT(eval["pooled_iou"].get<double>(), 3.0 * trivial);
    return eval["pooled_iou"].get<double>();
  };
  const double comparing = starterOn(imported, "starter-tiny-compare.pt");
  const double alone = starterOn(unposed, "starter-tiny.pt");
  std::cout << "comparing scans: IoU " << comparing << " against " << alone << " alone\n";

  // Fine-tuning starts from either by name: the one whose input the training asks for.
  for (const bool compare : {false, true}) {
    std::vector<std::string> tune = {"train",
                                     "--project",
                                     project,
                                     "--train-sets",
                                     std::to_string(imported["label_set_id"].get<std::int64_t>()),
                                     "--variant",
                                     "tiny",
                                     "--epochs",
                                     "1",
                                     "--init-from",
                                     "starter",
                                     "--out",
                                     (tmp / (compare ? "tuned-compare.pt" : "tuned.pt")).string(),
                                     "--json"};
    if (compare) tune.insert(tune.end() - 1, {"--residual-scans", "1,3,5"});
    const json tuned = runJson(tune);
    EXPECT_EQ(tuned["epochs"].size(), 1u);
    // Without --intensity the training feeds intensity as the starter was fed it.
    learning::ModelInfo starter;
    learning::loadModel((std::filesystem::path(DYNALABEL_SOURCE_DIR) / "models" /
                         (compare ? "starter-tiny-compare.pt" : "starter-tiny.pt"))
                            .string(),
                        starter);
    EXPECT_EQ(tuned["intensity"], learning::toString(starter.intensity));
    // ... and compares scans as it did.
    if (compare) {
      EXPECT_EQ(tuned["residual_form"], toString(starter.residual_form));
    }
  }
}

}  // namespace
}  // namespace dynalabel
