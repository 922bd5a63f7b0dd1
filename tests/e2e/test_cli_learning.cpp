// A short real training: 3D-MiniNet (tiny) on automatic labels of two simulated sequences,
// validated and evaluated on a third one's ground truth. It must lower its loss and beat a
// trivial predictor; inference stores a 'model' label set with probabilities.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/learning/model_file.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel {
namespace {
using nlohmann::json;
using test::runCli;
using test::runJson;

/// Simulates `scans` of `scenario` into tmp/scenario, imports and labels it: the label set id.
std::int64_t simulateAndLabel(const test::TempDir& tmp, const std::string& project,
                              const std::string& scenario, const std::string& seed,
                              const std::string& scans) {
  const std::string dir = (tmp / scenario).string();
  runJson({"simulate", "--out", dir, "--scenario", scenario, "--scans", scans, "--seed", seed,
           "--json"});
  runJson({"import", dir, "--project", project, "--location", scenario, "--json"});
  return runJson({"label", dir, "--project", project, "--json"})["label_set_id"];
}

/// Simulates a crowd into `dir` and imports it with its ground truth (location "elsewhere").
json simulateGroundTruth(const std::string& dir, const std::string& project,
                         const std::string& scans, const std::string& seed) {
  runJson({"simulate", "--out", dir, "--scenario", "crowd", "--scans", scans, "--seed", seed,
           "--json"});
  return runJson({"import", dir, "--project", project, "--location", "elsewhere", "--labels-as",
                  "ground_truth", "--json"});
}

/// Two auto-labelled sequences to train a tiny model on and a held-out crowd's ground truth to
/// validate it on, with the short training's command (6 epochs).
class CliShortTraining : public ::testing::Test {
 protected:
  test::TempDir tmp;
  std::string project = (tmp / "p.dlproj").string();
  json imported;      // the held-out crowd
  std::string truth;  // its ground truth's label set
  std::string model = (tmp / "tiny.pt").string();
  std::vector<std::string> train;

  CliShortTraining() {
    std::vector<std::int64_t> auto_sets;
    for (const auto& [scenario, seed] : {std::pair{"crowd", "31"}, std::pair{"mixed", "32"}})
      auto_sets.push_back(simulateAndLabel(tmp, project, scenario, seed, "30"));
    imported = simulateGroundTruth((tmp / "held-out").string(), project, "15", "33");
    truth = std::to_string(imported["label_set_id"].get<std::int64_t>());
    train = {"train",
             "--project",
             project,
             "--train-sets",
             std::to_string(auto_sets[0]) + "," + std::to_string(auto_sets[1]),
             "--val-sets",
             truth,
             "--variant",
             "tiny",
             "--epochs",
             "6",
             "--crops-per-scan",
             "2",
             "--learning-rate",
             "0.001",
             "--out",
             model,
             "--json"};
  }
};

TEST_F(CliShortTraining, ShortTrainingOnAutomaticLabelsBeatsATrivialPredictor) {
  const auto run = runCli(train);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json trained = json::parse(run.out);
  ASSERT_EQ(trained["epochs"].size(), 6u);
  const auto& epochs = trained["epochs"];
  // With --json each epoch's summary still reaches stderr (a long run is watched), and the
  // report holds the learning curve: validation IoU against the time spent.
  EXPECT_NE(run.err.find("epoch done 6/6: loss"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("min left"), std::string::npos) << run.err;
  for (std::size_t k = 1; k < epochs.size(); ++k)
    EXPECT_GT(epochs[k]["elapsed_seconds"].get<double>(),
              epochs[k - 1]["elapsed_seconds"].get<double>());
  EXPECT_LT(epochs.back()["train_loss"].get<double>(), epochs.front()["train_loss"].get<double>());
  double best = 0.0;
  for (const auto& e : epochs) best = std::max(best, e["val_iou"].get<double>());
  std::cout << "short training: loss " << epochs.front()["train_loss"] << " -> "
            << epochs.back()["train_loss"] << ", best validation IoU " << best << " (trivial "
            << trained["trivial_val_iou"] << ")\n";
  EXPECT_GT(best, trained["trivial_val_iou"].get<double>());

  // Asked again, the run resumes from its last checkpoint: nothing left to train, and the
  // history of the epochs before is kept.
  const json again = runJson(train);
  EXPECT_EQ(again["resumed_from_epoch"], 6);
  ASSERT_EQ(again["epochs"].size(), 6u);
  EXPECT_EQ(again["epochs"].back()["val_iou"], epochs.back()["val_iou"]);

  // Validation scores the labels inference makes scan by scan: the network's, then the k-NN
  // vote (the fusion over time after them is left to `infer`, see below).
  const json inferred = runJson({"infer", "--project", project, "--model", model, "--sequence",
                                 std::to_string(imported["sequence_id"].get<std::int64_t>()),
                                 "--no-temporal-fusion", "--json"});
  EXPECT_GT(inferred["seconds_per_scan"].get<double>(), 0.0);
  const json eval = runJson({"eval", "--project", project, "--pred-set",
                             std::to_string(inferred["label_set_id"].get<std::int64_t>()),
                             "--gt-set", truth, "--json"});
  EXPECT_GT(eval["pooled_iou"].get<double>(), trained["trivial_val_iou"].get<double>());
  // The model decides at the threshold its validation scans scored best at: of a grid that
  // holds 0.5, where the epochs were validated, so it scores no lower than the last epoch.
  const json& threshold = trained["moving_threshold"];
  EXPECT_GE(threshold["value"].get<double>(), 0.05 - 1e-6);  // learning::thresholdGrid()
  EXPECT_LE(threshold["value"].get<double>(), 0.95 + 1e-6);
  EXPECT_GE(threshold["val_iou"].get<double>(), epochs.back()["val_iou"].get<double>());
  EXPECT_EQ(inferred["moving_threshold"], threshold["value"]);
  // Validation counts what eval counts (the same points, 0.5-20 m, pooled, decided on the
  // probability as stored): at the model's threshold and at 0.5, where the epochs were validated.
  EXPECT_NEAR(threshold["val_iou"].get<double>(), eval["pooled_iou"].get<double>(), 0.002);
  const json at_half = runJson({"infer", "--project", project, "--model", model, "--sequence",
                                std::to_string(imported["sequence_id"].get<std::int64_t>()),
                                "--threshold", "0.5", "--no-temporal-fusion", "--json"});
  EXPECT_EQ(at_half["moving_threshold"], 0.5);
  EXPECT_NEAR(epochs.back()["val_iou"].get<double>(),
              runJson({"eval", "--project", project, "--pred-set",
                       std::to_string(at_half["label_set_id"].get<std::int64_t>()), "--gt-set",
                       truth, "--json"})["pooled_iou"]
                  .get<double>(),
              0.002);
  // Averaged with each scan's mirror image, it still finds what moves, and its set says so. It
  // decides at the threshold chosen on the validation scans averaged so, and scores what that
  // validation scored.
  const json flipped = runJson({"infer", "--project", project, "--model", model, "--sequence",
                                std::to_string(imported["sequence_id"].get<std::int64_t>()),
                                "--flip-average", "--no-temporal-fusion", "--json"});
  const double flipped_iou = runJson({"eval", "--project", project, "--pred-set",
                                      std::to_string(flipped["label_set_id"].get<std::int64_t>()),
                                      "--gt-set", truth, "--json"})["pooled_iou"]
                                 .get<double>();
  EXPECT_GT(flipped_iou, trained["trivial_val_iou"].get<double>());
  const json& flip_threshold = threshold["flip_average"];
  EXPECT_EQ(flipped["moving_threshold"], flip_threshold["value"]);
  EXPECT_NEAR(flip_threshold["val_iou"].get<double>(), flipped_iou, 0.002);
  std::cout << "mirror average: threshold " << flip_threshold["value"] << " (plain "
            << threshold["value"] << "), IoU " << flipped_iou << "\n";
  // Fused over time, as infer labels by default, it still finds what moves.
  const json fused =
      runJson({"infer", "--project", project, "--model", model, "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--json"});
  EXPECT_TRUE(fused["temporal_fusion"].get<bool>());
  const double fused_iou = runJson({"eval", "--project", project, "--pred-set",
                                    std::to_string(fused["label_set_id"].get<std::int64_t>()),
                                    "--gt-set", truth, "--json"})["pooled_iou"]
                               .get<double>();
  EXPECT_GT(fused_iou, trained["trivial_val_iou"].get<double>());
  std::cout << "fused over time: IoU " << fused_iou << " (scan by scan "
            << eval["pooled_iou"].get<double>() << ")\n";
  // Without the vote each point keeps its pixel's label, and its set says so.
  const json unvoted =
      runJson({"infer", "--project", project, "--model", model, "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--no-knn", "--json"});
  store::Project p(project, store::Project::Mode::ReadOnly);
  const auto set = p.labelSet(inferred["label_set_id"]);
  EXPECT_FALSE(json::parse(set.params)["flip_average"].get<bool>());
  EXPECT_TRUE(json::parse(set.params)["knn"].get<bool>());
  EXPECT_FALSE(json::parse(p.labelSet(unvoted["label_set_id"]).params)["knn"].get<bool>());
  EXPECT_TRUE(json::parse(p.labelSet(flipped["label_set_id"]).params)["flip_average"].get<bool>());
  EXPECT_EQ(set.kind, store::LabelSetKind::Model);
  EXPECT_TRUE(set.model_id.has_value());
  EXPECT_TRUE(p.loadFlags(set.id, 3).has_value());  // probabilities
  // Fine-tuning starts from the trained weights (here with half an epoch of warm-up): its first
  // epoch's loss is below that of the first epoch from random weights.
  std::vector<std::string> tune = train;
  tune[tune.size() - 2] = (tmp / "tuned.pt").string();
  tune[10] = "1";  // --epochs
  tune.insert(tune.end() - 1, {"--init-from", model});
  std::vector<std::string> long_warmup = tune;
  long_warmup.insert(long_warmup.end() - 1, {"--warmup-epochs", "2"});
  const auto too_long = runCli(long_warmup);
  EXPECT_EQ(too_long.exit_code, 1);
  EXPECT_NE(too_long.err.find("warm-up must be between 0 and the number of epochs"),
            std::string::npos)
      << too_long.err;
  tune.insert(tune.end() - 1, {"--warmup-epochs", "0.5"});
  const json tuned = runJson(tune);
  ASSERT_EQ(tuned["epochs"].size(), 1u);
  EXPECT_LT(tuned["epochs"][0]["train_loss"].get<double>(),
            epochs.front()["train_loss"].get<double>());
  // ... and only for the variant it was trained as.
  std::vector<std::string> wrong = tune;
  wrong[8] = "small";  // --variant
  const auto mismatch = runCli(wrong);
  EXPECT_EQ(mismatch.exit_code, 1);
  EXPECT_NE(mismatch.err.find("is a 'tiny' model"), std::string::npos) << mismatch.err;
  // ... and with the intensity encoding its weights expect.
  std::vector<std::string> raw = tune;
  raw.insert(raw.end() - 1, {"--intensity", "raw"});
  const auto other_intensity = runCli(raw);
  EXPECT_EQ(other_intensity.exit_code, 1);
  EXPECT_NE(other_intensity.err.find("was trained on scan_rank intensity"), std::string::npos)
      << other_intensity.err;

  // A model that does not fit is a clear error.
  test::writeText(tmp / "broken.pt", "xx");
  const auto broken = runCli(
      {"infer", "--project", project, "--model", (tmp / "broken.pt").string(), "--sequence", "1"});
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("not a model file"), std::string::npos) << broken.err;
}

// Three options that leave a training's draws and weights as they are: recomputing the batch
// normalizations' statistics, averaging the last epochs' weights and keeping the best epoch's.
TEST_F(CliShortTraining, BatchNormStatisticsWeightAveragingAndTheBestEpochLeaveTheTrainingAsItIs) {
  // Recomputing the batch normalizations' statistics after each epoch draws its own crops: the
  // training's draws and weights stay as they are, so its losses are those of a run without it.
  std::vector<std::string> short_run = train;
  short_run[10] = "2";  // --epochs
  short_run[12] = "1";  // --crops-per-scan
  short_run.insert(short_run.end() - 1, "--no-resume");
  std::vector<json> losses;
  for (const char* crops : {"0", "30"}) {
    std::vector<std::string> run_with = short_run;
    run_with[16] = (tmp / (std::string("bn") + crops + ".pt")).string();  // --out
    run_with.insert(run_with.end() - 1, {"--batchnorm-crops", crops});
    losses.push_back(runJson(run_with)["epochs"]);
  }
  ASSERT_EQ(losses[0].size(), 2u);
  ASSERT_EQ(losses[1].size(), 2u);
  for (std::size_t e = 0; e < 2; ++e)
    EXPECT_NEAR(losses[1][e]["train_loss"].get<double>(), losses[0][e]["train_loss"].get<double>(),
                1e-4 * losses[0][e]["train_loss"].get<double>())
        << "epoch " << e + 1;
  std::vector<std::string> negative = short_run;
  negative.insert(negative.end() - 1, {"--batchnorm-crops", "-1"});
  EXPECT_NE(runCli(negative).err.find("batch normalization crops must not be negative"),
            std::string::npos);

  // Averaging the last epochs' weights does not change the training either; the model written
  // is the average, validated once more, and a resumed run finds the same average in its
  // checkpoint.
  std::vector<std::string> averaged = train;
  averaged[10] = "2";                             // --epochs
  averaged[12] = "1";                             // --crops-per-scan
  averaged[16] = (tmp / "averaged.pt").string();  // --out
  averaged.insert(averaged.end() - 1, {"--average-last-epochs", "2"});
  const json average_run = runJson(averaged);
  ASSERT_EQ(average_run["epochs"].size(), 2u);
  for (std::size_t e = 0; e < 2; ++e)
    EXPECT_NEAR(average_run["epochs"][e]["train_loss"].get<double>(),
                losses[0][e]["train_loss"].get<double>(),
                1e-4 * losses[0][e]["train_loss"].get<double>());
  ASSERT_TRUE(average_run.contains("average")) << average_run.dump();
  EXPECT_EQ(average_run["average"]["epochs"], 2);
  const double average_iou = average_run["average"]["val_iou"].get<double>();
  EXPECT_GE(average_iou, 0.0);
  EXPECT_LE(average_iou, 1.0);
  // The file written is the averaged model: eval of its labels is the average's validation at
  // the threshold chosen for it, and no lower than at 0.5.
  const json average_labels =
      runJson({"infer", "--project", project, "--model", averaged[16], "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--no-temporal-fusion",
               "--json"});
  const json average_eval =
      runJson({"eval", "--project", project, "--pred-set",
               std::to_string(average_labels["label_set_id"].get<std::int64_t>()), "--gt-set",
               truth, "--json"});
  EXPECT_NEAR(average_eval["pooled_iou"].get<double>(),
              average_run["moving_threshold"]["val_iou"].get<double>(), 0.002);
  EXPECT_GE(average_run["moving_threshold"]["val_iou"].get<double>(), average_iou);
  const json resumed_average = runJson(averaged);
  EXPECT_EQ(resumed_average["resumed_from_epoch"], 2);
  EXPECT_EQ(resumed_average["average"]["epochs"], 2);
  EXPECT_NEAR(resumed_average["average"]["val_iou"].get<double>(), average_iou, 1e-9);
  std::vector<std::string> too_many = short_run;
  too_many.insert(too_many.end() - 1, {"--average-last-epochs", "3"});
  EXPECT_NE(runCli(too_many).err.find("epochs to average must be between 0 and the number"),
            std::string::npos);

  // Keeping the best epoch: the same epochs, the model written is the one of the highest
  // validation IoU (the later of equals), and its threshold is chosen for its weights.
  std::vector<std::string> best = short_run;
  best[16] = (tmp / "best.pt").string();  // --out
  best.insert(best.end() - 1, "--keep-best-epoch");
  const json best_run = runJson(best);
  ASSERT_EQ(best_run["epochs"].size(), 2u);
  int best_epoch = 0;
  double best_iou = -1.0;
  for (std::size_t e = 0; e < 2; ++e) {
    const json& epoch = best_run["epochs"][e];
    EXPECT_NEAR(epoch["train_loss"].get<double>(), losses[0][e]["train_loss"].get<double>(),
                1e-4 * losses[0][e]["train_loss"].get<double>());
    if (epoch["val_iou"].get<double>() >= best_iou) {
      best_iou = epoch["val_iou"].get<double>();
      best_epoch = epoch["epoch"].get<int>();
    }
  }
  ASSERT_TRUE(best_run.contains("best_epoch")) << best_run.dump();
  EXPECT_EQ(best_run["best_epoch"]["epoch"], best_epoch);
  EXPECT_EQ(best_run["best_epoch"]["val_iou"].get<double>(), best_iou);
  EXPECT_GE(best_run["moving_threshold"]["val_iou"].get<double>(), best_iou - 1e-9);
  const json best_labels =
      runJson({"infer", "--project", project, "--model", best[16], "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--no-temporal-fusion",
               "--json"});
  const json best_eval = runJson({"eval", "--project", project, "--pred-set",
                                  std::to_string(best_labels["label_set_id"].get<std::int64_t>()),
                                  "--gt-set", truth, "--json"});
  EXPECT_NEAR(best_eval["pooled_iou"].get<double>(),
              best_run["moving_threshold"]["val_iou"].get<double>(), 0.002);
  std::vector<std::string> unvalidated = best;
  unvalidated.erase(unvalidated.begin() + 5, unvalidated.begin() + 7);  // --val-sets IDS
  const auto no_validation = runCli(unvalidated);
  EXPECT_EQ(no_validation.exit_code, 1);
  EXPECT_NE(no_validation.err.find("keeping the best epoch needs validation sets"),
            std::string::npos)
      << no_validation.err;
  std::vector<std::string> both = best;
  both.insert(both.end() - 1, {"--average-last-epochs", "1"});
  EXPECT_NE(runCli(both).err.find("not both"), std::string::npos);
}

// A model that compares each scan with earlier ones: trained and run on posed sequences, it
// records its offsets, fine-tuning keeps them, and a sequence without poses is refused before
// anything is written.
TEST(CliLearning, AModelWithResidualsComparesScansAlongTheirPoses) {
  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  const std::int64_t auto_set = simulateAndLabel(tmp, project, "crowd", "41", "30");
  const std::string held_out = (tmp / "held-out").string();
  const json imported = simulateGroundTruth(held_out, project, "12", "43");
  const std::string truth = std::to_string(imported["label_set_id"].get<std::int64_t>());
  const std::string model = (tmp / "residual.pt").string();
  std::vector<std::string> train = {"train",
                                    "--project",
                                    project,
                                    "--train-sets",
                                    std::to_string(auto_set),
                                    "--val-sets",
                                    truth,
                                    "--variant",
                                    "tiny",
                                    "--epochs",
                                    "4",
                                    "--crops-per-scan",
                                    "2",
                                    "--residual-scans",
                                    "1,3",
                                    "--residual-pose-noise",
                                    "0.02",
                                    "--residual-pose-noise-deg",
                                    "0.1",
                                    "--no-knn",
                                    "--out",
                                    model,
                                    "--json"};
  const json trained = runJson(train);
  EXPECT_EQ(trained["residual_offsets"], json({1, 3}));
  EXPECT_EQ(trained["residual_form"], "both");  // a fresh training's
  const auto jobs = store::Project(project, store::Project::Mode::ReadOnly).jobs();
  ASSERT_FALSE(jobs.empty());
  const json recorded = json::parse(jobs.back().params);
  EXPECT_EQ(recorded["residual_pose_noise_m"], 0.02);
  EXPECT_EQ(recorded["residual_pose_noise_deg"], 0.1);
  EXPECT_EQ(recorded["residual_refine_poses"], "auto");  // refined where ICP finds them off
  EXPECT_FALSE(recorded["validation_knn"].get<bool>());  // validated as infer --no-knn labels
  double best = 0.0;
  for (const auto& e : trained["epochs"]) best = std::max(best, e["val_iou"].get<double>());
  EXPECT_GT(best, trained["trivial_val_iou"].get<double>());

  const json inferred =
      runJson({"infer", "--project", project, "--model", model, "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--no-knn", "--json"});
  EXPECT_EQ(inferred["scans"], 12);
  // The residuals are taken along poses refined by ICP, and the label set says so.
  EXPECT_TRUE(inferred["poses_refined"].get<bool>());
  EXPECT_NE(inferred["pose_summary"].get<std::string>().find("11 scan pairs"), std::string::npos)
      << inferred["pose_summary"];

  // Asked to take the poses as they are, nothing is checked.
  const json as_given =
      runJson({"infer", "--project", project, "--model", model, "--sequence",
               std::to_string(imported["sequence_id"].get<std::int64_t>()), "--refine-poses",
               "never", "--no-knn", "--no-temporal-fusion", "--json"});
  EXPECT_FALSE(as_given["poses_refined"].get<bool>());
  EXPECT_EQ(as_given["pose_summary"], "");
  // The training's auto mode kept the simulator's exact poses, so this inference takes the
  // residuals as validation did (the pose noise is the training scans' only): eval's IoU is the
  // validation's at the model's threshold, both without the k-NN vote and scan by scan.
  const json eval = runJson({"eval", "--project", project, "--pred-set",
                             std::to_string(as_given["label_set_id"].get<std::int64_t>()),
                             "--gt-set", truth, "--json"});
  EXPECT_NEAR(trained["moving_threshold"]["val_iou"].get<double>(),
              eval["pooled_iou"].get<double>(), 0.002);
  for (const json& run : {inferred, as_given}) {
    for (const auto& set : store::Project(project, store::Project::Mode::ReadOnly)
                               .labelSets(imported["sequence_id"].get<std::int64_t>()))
      if (set.id == run["label_set_id"].get<std::int64_t>()) {
        EXPECT_EQ(json::parse(set.params)["poses_refined"], run["poses_refined"]);
        EXPECT_EQ(json::parse(set.params)["residual_form"], "both");  // as the model compares
      }
  }

  // Fine-tuning needs the same offsets.
  std::vector<std::string> tune = {"train",
                                   "--project",
                                   project,
                                   "--train-sets",
                                   std::to_string(auto_set),
                                   "--variant",
                                   "tiny",
                                   "--epochs",
                                   "1",
                                   "--init-from",
                                   model,
                                   "--out",
                                   (tmp / "tuned.pt").string()};
  const auto alone = runCli(tune);
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_NE(alone.err.find("needs the same residual offsets"), std::string::npos) << alone.err;
  // ... and the same form of residuals.
  std::vector<std::string> by_span = tune;
  by_span.insert(by_span.end(), {"--residual-scans", "1,3", "--residual-form", "span"});
  const auto other_form = runCli(by_span);
  EXPECT_EQ(other_form.exit_code, 1);
  EXPECT_NE(other_form.err.find("compares scans by the pixel's and the span's residuals; "
                                "fine-tuning it needs the same (--residual-form both)"),
            std::string::npos)
      << other_form.err;
  // Pose noise varies residuals, so it needs some.
  tune.insert(tune.end(), {"--residual-pose-noise", "0.02"});
  const auto noise_alone = runCli(tune);
  EXPECT_EQ(noise_alone.exit_code, 1);
  EXPECT_NE(noise_alone.err.find("pose noise varies the residuals"), std::string::npos)
      << noise_alone.err;

  // The same held-out scans without their poses: refused, and no label set is left behind.
  const std::string unposed = (tmp / "unposed").string();
  std::filesystem::copy(held_out, unposed, std::filesystem::copy_options::recursive);
  std::filesystem::remove(std::filesystem::path(unposed) / "sequences" / "00" / "poses.txt");
  const json bare = runJson({"import", unposed, "--project", project, "--location", "bare",
                             "--labels-as", "ground_truth", "--json"});
  const std::size_t sets_before = store::Project(project, store::Project::Mode::ReadOnly)
                                      .labelSets(bare["sequence_id"].get<std::int64_t>())
                                      .size();
  const auto refused = runCli({"infer", "--project", project, "--model", model, "--sequence",
                               std::to_string(bare["sequence_id"].get<std::int64_t>())});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("has no poses"), std::string::npos) << refused.err;
  const auto unknown_mode =
      runCli({"infer", "--project", project, "--model", model, "--sequence",
              std::to_string(bare["sequence_id"].get<std::int64_t>()), "--refine-poses", "often"});
  EXPECT_EQ(unknown_mode.exit_code, 1);
  EXPECT_NE(unknown_mode.err.find("auto, always or never"), std::string::npos) << unknown_mode.err;
  EXPECT_EQ(store::Project(project, store::Project::Mode::ReadOnly)
                .labelSets(bare["sequence_id"].get<std::int64_t>())
                .size(),
            sets_before);
}

// A sequence whose automatic labels train and whose ground truth validates is opened once: its
// poses are refined once for both, and the training reports the refinement's progress.
// Both forms of residuals at once: the model records the form, and fine-tuning and inference
// compare as it does (two channels per earlier scan, which its weights would refuse otherwise)
// without being told.
TEST(CliLearning, AModelComparingByBothFormsIsFineTunedAndRunAsItWasTrained) {
  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  const std::int64_t auto_set = simulateAndLabel(tmp, project, "crowd", "51", "12");
  const std::string model = (tmp / "both.pt").string();
  std::vector<std::string> train = {"train",
                                    "--project",
                                    project,
                                    "--train-sets",
                                    std::to_string(auto_set),
                                    "--variant",
                                    "tiny",
                                    "--epochs",
                                    "1",
                                    "--residual-scans",
                                    "1,3",
                                    "--residual-form",
                                    "both",
                                    "--no-resume",
                                    "--out",
                                    model,
                                    "--json"};
  const json trained = runJson(train);
  EXPECT_EQ(trained["residual_form"], "both");

  const std::string tuned = (tmp / "tuned.pt").string();
  const json fine_tuned =
      runJson({"train", "--project", project, "--train-sets", std::to_string(auto_set), "--variant",
               "tiny", "--epochs", "1", "--residual-scans", "1,3", "--init-from", model,
               "--no-resume", "--out", tuned, "--json"});
  EXPECT_EQ(fine_tuned["residual_form"], "both");  // the starting model's

  const std::int64_t sequence =
      store::Project(project, store::Project::Mode::ReadOnly).labelSet(auto_set).sequence_id;
  const json inferred = runJson({"infer", "--project", project, "--model", tuned, "--sequence",
                                 std::to_string(sequence), "--json"});
  EXPECT_EQ(inferred["scans"], 12);
  for (const auto& set :
       store::Project(project, store::Project::Mode::ReadOnly).labelSets(sequence))
    if (set.id == inferred["label_set_id"].get<std::int64_t>()) {
      EXPECT_EQ(json::parse(set.params)["residual_form"], "both");
    }
}

// Validated on two sequences, a training scores each on its own as `eval` scores what `infer`
// labels there, names them in its report and its epochs' summaries, and pools them as one.
TEST(CliLearning, EachValidationSetIsScoredAsEvalScoresItsSequence) {
  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  const json crowd = simulateGroundTruth((tmp / "crowd").string(), project, "10", "51");
  const json labelled =
      runJson({"label", (tmp / "crowd").string(), "--project", project, "--json"});
  const std::string dir = (tmp / "street").string();
  runJson(
      {"simulate", "--out", dir, "--scenario", "mixed", "--scans", "8", "--seed", "52", "--json"});
  const json street =
      runJson({"import", dir, "--project", project, "--labels-as", "ground_truth", "--json"});
  const auto id = [](const json& j, const char* key) {
    return std::to_string(j[key].get<std::int64_t>());
  };
  const auto run =
      runCli({"train", "--project", project, "--train-sets", id(labelled, "label_set_id"),
              "--val-sets", id(crowd, "label_set_id") + "," + id(street, "label_set_id"),
              "--variant", "tiny", "--epochs", "2", "--out", (tmp / "tiny.pt").string(), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json trained = json::parse(run.out);
  const json& sets = trained["val_set_scores"];
  ASSERT_EQ(sets.size(), 2u) << trained.dump();
  // Named by set id, sequence and set name (imported sets of many sequences are named alike):
  // the location given at import, else the dataset's folder and the sequence.
  const std::string crowd_name = "set " + id(crowd, "label_set_id") + " (elsewhere: ";
  EXPECT_EQ(sets[0]["name"].get<std::string>().rfind(crowd_name, 0), 0u) << sets[0]["name"];
  EXPECT_EQ(sets[1]["name"].get<std::string>().rfind(
                "set " + id(street, "label_set_id") + " (street/00: ", 0),
            0u)
      << sets[1]["name"];
  EXPECT_EQ(sets[0]["scans"], 10);
  EXPECT_EQ(sets[1]["scans"], 8);
  EXPECT_EQ(trained["val_scans"], 18);
  for (const auto& epoch : trained["epochs"]) EXPECT_EQ(epoch["val_by_set"].size(), 2u);
  // Each epoch's summary on stderr names the sets' scores beside the pooled one.
  EXPECT_NE(run.err.find("epoch done 2/2: loss"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(" (" + crowd_name), std::string::npos) << run.err;
  // Each set at the written threshold is what eval says of infer's labels of its sequence.
  std::vector<double> by_eval;
  for (const json* imported : {&crowd, &street}) {
    const json inferred =
        runJson({"infer", "--project", project, "--model", (tmp / "tiny.pt").string(), "--sequence",
                 id(*imported, "sequence_id"), "--no-temporal-fusion", "--json"});
    by_eval.push_back(
        runJson({"eval", "--project", project, "--pred-set", id(inferred, "label_set_id"),
                 "--gt-set", id(*imported, "label_set_id"), "--json"})["pooled_iou"]
            .get<double>());
  }
  std::cout << "by validation set: " << sets[0]["val_iou"] << " / " << sets[1]["val_iou"]
            << ", eval " << by_eval[0] << " / " << by_eval[1] << ", pooled "
            << trained["moving_threshold"]["val_iou"] << "\n";
  EXPECT_NEAR(sets[0]["val_iou"].get<double>(), by_eval[0], 0.002);
  EXPECT_NEAR(sets[1]["val_iou"].get<double>(), by_eval[1], 0.002);
  // The pooled figure lies between the sets' (it is their counts added).
  const double pooled = trained["moving_threshold"]["val_iou"].get<double>();
  EXPECT_GE(pooled, std::min(by_eval[0], by_eval[1]) - 0.002);
  EXPECT_LE(pooled, std::max(by_eval[0], by_eval[1]) + 0.002);
  // The model file keeps the record, beside the ids of the sets it was validated on.
  learning::ModelInfo model;
  learning::loadModel((tmp / "tiny.pt").string(), model);
  EXPECT_EQ(model.training["val_set_scores"], sets);
  EXPECT_EQ(model.training["val_sets"],
            json::array({crowd["label_set_id"], street["label_set_id"]}));
}

TEST(CliLearning, ASequenceThatTrainsAndValidatesHasItsPosesRefinedOnce) {
  test::TempDir tmp;
  const std::string project = (tmp / "p.dlproj").string();
  const std::string dir = (tmp / "crowd").string();
  const json imported = simulateGroundTruth(dir, project, "8", "47");
  const json labelled = runJson({"label", dir, "--project", project, "--json"});
  const auto run =
      runCli({"train", "--project", project, "--train-sets",
              std::to_string(labelled["label_set_id"].get<std::int64_t>()), "--val-sets",
              std::to_string(imported["label_set_id"].get<std::int64_t>()), "--variant", "tiny",
              "--epochs", "1", "--residual-scans", "1", "--refine-poses", "always", "--out",
              (tmp / "tiny.pt").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto count = [&](const std::string& line) {
    std::size_t n = 0;
    for (auto at = run.err.find(line); at != std::string::npos; at = run.err.find(line, at + 1))
      ++n;
    return n;
  };
  // 8 scans, 7 consecutive pairs aligned, in each of the refinement's two rounds.
  EXPECT_EQ(count("pose refinement (1/2): 7/7"), 1u) << run.err;
  EXPECT_EQ(count("pose refinement (2/2): 7/7"), 1u) << run.err;
}

}  // namespace
}  // namespace dynalabel
