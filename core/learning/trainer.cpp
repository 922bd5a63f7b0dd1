#include "core/learning/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/evaluation/segmentation_metrics.hpp"
#include "core/learning/batchnorm_statistics.hpp"
#include "core/learning/lovasz_loss.hpp"
#include "core/learning/model_file.hpp"
#include "core/learning/network_input.hpp"
#include "core/learning/sensor_height_view.hpp"
#include "core/learning/training_checkpoint.hpp"
#include "core/learning/training_samples.hpp"
#include "core/learning/training_start.hpp"
#include "core/learning/validation.hpp"
#include "core/learning/weight_average.hpp"

namespace dynalabel::learning {
namespace F = torch::nn::functional;

namespace {

/// A setting as a job records it, also before the starting model is read: the config's own,
/// else the fresh training's default, else the starting model's.
template <typename Setting>
std::string settingName(const std::optional<Setting>& own, Setting fresh,
                        const TrainConfig& config) {
  if (own) return toString(*own);
  return config.init_from.empty() ? toString(fresh) : "the starting model's";
}

}  // namespace

nlohmann::json TrainConfig::toJson() const {
  nlohmann::json j = {{"variant", toString(variant)},
                      {"epochs", epochs},
                      {"learning_rate", learning_rate},
                      {"batch", batch},
                      {"crop_columns", crop_columns},
                      {"crops_per_scan", crops_per_scan},
                      {"label_smoothing", label_smoothing},
                      {"flip_probability", flip_probability},
                      {"intensity", settingName(intensity, kFreshTrainingIntensity, *this)},
                      {"residual_offsets", residual_offsets},
                      {"height_jitter_m", height_jitter_m},
                      {"height_jitter_reprojects", height_jitter_reprojects},
                      {"scale_jitter", scale_jitter},
                      {"pixel_dropout", pixel_dropout},
                      {"batchnorm_crops", batchnorm_crops},
                      {"average_last_epochs", average_last_epochs},
                      {"seed", seed},
                      {"max_train_scans", max_train_scans},
                      {"class_weighting", class_weighting},
                      {"final_learning_rate_fraction", final_learning_rate_fraction},
                      {"warmup_epochs", warmup_epochs},
                      {"init_from", init_from},
                      {"val_min_range_m", val_min_range_m},
                      {"val_max_range_m", val_max_range_m},
                      {"validation_knn", validation_knn}};
  // Only where it is used: a checkpoint written before the option existed still resumes.
  if (lovasz_weight != 0.0) j["lovasz_weight"] = lovasz_weight;
  if (keep_best_epoch) j["keep_best_epoch"] = true;
  if (residual_pose_noise_m != 0.0) j["residual_pose_noise_m"] = residual_pose_noise_m;
  if (residual_pose_noise_deg != 0.0) j["residual_pose_noise_deg"] = residual_pose_noise_deg;
  if (!residual_offsets.empty()) {
    j["residual_refine_poses"] = residual_refine_poses;
    j["residual_form"] = settingName(residual_form, kFreshTrainingResidualForm, *this);
  }
  return j;
}

double learningRateAt(const TrainConfig& config, int epoch) {
  constexpr double kPi = 3.14159265358979323846;
  if (config.epochs <= 1) return config.learning_rate;
  const double progress =
      static_cast<double>(std::clamp(epoch, 1, config.epochs) - 1) / (config.epochs - 1);
  const double floor = config.learning_rate * config.final_learning_rate_fraction;
  return floor + 0.5 * (config.learning_rate - floor) * (1.0 + std::cos(kPi * progress));
}

double learningRateAt(const TrainConfig& config, int epoch, std::size_t step,
                      std::size_t steps_per_epoch) {
  const double rate = learningRateAt(config, epoch);
  const double warmup_steps = config.warmup_epochs * static_cast<double>(steps_per_epoch);
  // Counted over the whole run, so a resumed run continues the same ramp.
  const double done = static_cast<double>(epoch - 1) * static_cast<double>(steps_per_epoch) +
                      static_cast<double>(step) + 1.0;
  return done < warmup_steps ? rate * done / warmup_steps : rate;
}

namespace {

// The keys of the run's JSON (train --json, checkpoints' history, the model file).
void addScore(nlohmann::json& j, const ValidationScore& s) {
  j["val_iou"] = s.iou;
  j["val_precision"] = s.precision;
  j["val_recall"] = s.recall;
}

/// The number under `key`, 0 where there is none; JSON writes a NaN (a loss that diverged) as
/// null, read back as NaN.
double numberOf(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return 0.0;
  return it->is_null() ? std::numeric_limits<double>::quiet_NaN() : it->get<double>();
}

ValidationScore scoreFromJson(const nlohmann::json& j) {
  return {numberOf(j, "val_iou"), numberOf(j, "val_precision"), numberOf(j, "val_recall")};
}

nlohmann::json scoresToJson(const std::vector<ValidationScore>& scores) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& score : scores) {
    nlohmann::json j = nlohmann::json::object();
    addScore(j, score);
    out.push_back(std::move(j));
  }
  return out;
}

// A checkpoint continues a run with the same settings; the number of epochs may differ (train
// longer, or stop now with what the checkpoint has).
bool sameTraining(const std::string& checkpoint_config, const TrainConfig& config) {
  auto stored = nlohmann::json::parse(checkpoint_config, nullptr, false);
  if (stored.is_discarded() || !stored.is_object()) return false;
  auto current = config.toJson();
  stored.erase("epochs");
  current.erase("epochs");
  return stored == current;
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

/// "loss 0.412, validation IoU 0.63, 41 s per epoch, 8.9 min left" (what a user watches).
std::string epochSummary(const EpochReport& e, bool no_validation,
                         const std::vector<std::string>& set_names, double seconds_left) {
  std::string text = "loss " + fixed(e.train_loss, 4);
  text += no_validation ? ", no validation set" : ", validation IoU " + fixed(e.val.iou, 3);
  for (std::size_t k = 0; k < e.val_by_set.size() && k < set_names.size(); ++k)
    text += (k == 0 ? " (" : ", ") + set_names[k] + " " + fixed(e.val_by_set[k].iou, 3) +
            (k + 1 == e.val_by_set.size() ? ")" : "");
  text +=
      ", " + fixed(e.seconds, 0) + " s per epoch, " + fixed(seconds_left / 60.0, 1) + " min left";
  return text;
}

/// The augmentations beyond the flip, each drawn uniformly up to its configured extent.
void augment(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target,
             const TrainConfig& config, const Normalization& norm, std::mt19937_64& rng) {
  auto symmetric = [&](double extent) {
    return static_cast<float>(std::uniform_real_distribution<double>(-extent, extent)(rng));
  };
  if (config.height_jitter_m > 0.0) {
    const float dz = symmetric(config.height_jitter_m);  // every z rises by dz: the sensor sinks
    if (config.height_jitter_reprojects)
      viewFromHeight(image, mask, target, -dz, norm);
    else
      shiftHeight(image, mask, dz, norm);
  }
  if (config.scale_jitter > 0.0)
    scaleScene(image, mask, 1.0f + symmetric(config.scale_jitter), norm);
  if (config.pixel_dropout > 0.0)
    dropPixels(image, mask, target,
               std::uniform_real_distribution<double>(0.0, config.pixel_dropout)(rng));
}

struct Batch {
  torch::Tensor images, masks, targets;
};

/// One training crop of each picked scan, anywhere around the sweep (the image wraps at its
/// ends), flipped and augmented as configured.
Batch drawBatch(const std::vector<Sample>& train, const std::vector<std::size_t>& picks,
                const TrainConfig& config, const Normalization& norm, std::mt19937_64& rng) {
  std::vector<torch::Tensor> images, masks, targets;
  for (const std::size_t k : picks) {
    const Sample& s = train[k];
    const std::int64_t offset =
        std::uniform_int_distribution<std::int64_t>(0, s.image.size(-1) - 1)(rng);
    auto crop = [&](const torch::Tensor& t) { return wrappedCrop(t, offset, config.crop_columns); };
    torch::Tensor image = crop(s.image).to(torch::kFloat), mask = crop(s.mask).to(torch::kFloat);
    torch::Tensor target = crop(s.target).to(torch::kLong);
    target.masked_fill_(target < 0, kIgnore);
    if (std::uniform_real_distribution<double>(0, 1)(rng) < config.flip_probability)
      flipHorizontally(image, mask, target, norm);
    augment(image, mask, target, config, norm, rng);
    images.push_back(image);
    masks.push_back(mask);
    targets.push_back(target);
  }
  return {torch::stack(images), torch::stack(masks), torch::stack(targets)};
}

}  // namespace

nlohmann::json averageToJson(const AverageReport& average) {
  nlohmann::json out = {{"epochs", average.epochs}};
  addScore(out, average.val);
  return out;
}

nlohmann::json bestEpochToJson(const BestEpochReport& best) {
  nlohmann::json out = {{"epoch", best.epoch}};
  addScore(out, best.val);
  return out;
}

nlohmann::json validationSetsToJson(const std::vector<ValidationSetReport>& sets) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& set : sets) {
    nlohmann::json j = {{"name", set.name}, {"scans", set.scans}};
    addScore(j, set.val);
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json thresholdToJson(const TrainReport& report) {
  nlohmann::json out = {{"value", report.moving_threshold}};
  if (report.val_scans == 0) return out;
  addScore(out, report.threshold_val);
  nlohmann::json mirrored = {{"value", report.flip_average_threshold}};
  addScore(mirrored, report.flip_average_threshold_val);
  out["flip_average"] = mirrored;
  return out;
}

EpochReport epochFromJson(const nlohmann::json& j) {
  EpochReport e;
  const double epoch = numberOf(j, "epoch");
  e.epoch = std::isfinite(epoch) ? static_cast<int>(epoch) : 0;
  e.train_loss = numberOf(j, "train_loss");
  e.val = scoreFromJson(j);
  if (const auto by_set = j.find("val_by_set"); by_set != j.end() && by_set->is_array())
    for (const auto& score : *by_set)
      e.val_by_set.push_back(score.is_object() ? scoreFromJson(score) : ValidationScore{});
  e.seconds = numberOf(j, "seconds");
  e.elapsed_seconds = numberOf(j, "elapsed_seconds");
  return e;
}

nlohmann::json epochsToJson(const std::vector<EpochReport>& epochs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : epochs) {
    nlohmann::json epoch = {{"epoch", e.epoch},
                            {"train_loss", e.train_loss},
                            {"seconds", e.seconds},
                            {"elapsed_seconds", e.elapsed_seconds}};
    addScore(epoch, e.val);
    if (!e.val_by_set.empty()) epoch["val_by_set"] = scoresToJson(e.val_by_set);
    out.push_back(std::move(epoch));
  }
  return out;
}

TrainReport trainModel(const ScanSource& train_source, const ScanSource& val_source,
                       const TrainConfig& requested, const std::string& out_model,
                       const nlohmann::json& provenance, const jobs::JobContext& context) {
  // Read first: a wrong file fails before minutes of loading scans.
  const std::optional<StartingModel> starting = readStartingModel(requested);
  return trainModel(train_source, val_source, requested, starting ? &*starting : nullptr, out_model,
                    provenance, context);
}

TrainReport trainModel(const ScanSource& train_source, const ScanSource& val_source,
                       const TrainConfig& requested, const StartingModel* starting,
                       const std::string& out_model, const nlohmann::json& provenance,
                       const jobs::JobContext& context) {
  if (train_source.size == 0) fail("no scans to train on");
  if (val_source.size > 0 &&
      (val_source.rows != train_source.rows || val_source.columns != train_source.columns))
    fail("the validation scans have another range image size than the training scans");
  if (requested.epochs < 1 || requested.batch < 1 || requested.crop_columns < 16 ||
      requested.crop_columns % 16 != 0)
    fail("epochs and batch must be positive, crop columns a positive multiple of 16");
  if (!(requested.final_learning_rate_fraction > 0.0 &&
        requested.final_learning_rate_fraction <= 1.0))
    fail("the final learning rate fraction must be in (0, 1]");
  if (requested.batchnorm_crops < 0) fail("the batch normalization crops must not be negative");
  if (requested.average_last_epochs < 0 || requested.average_last_epochs > requested.epochs)
    fail("the epochs to average must be between 0 and the number of epochs");
  if (requested.keep_best_epoch && requested.average_last_epochs > 0)
    fail(
        "keep the best epoch or average the last epochs, not both: each chooses the weights "
        "written");
  if (!(requested.warmup_epochs >= 0.0) || requested.warmup_epochs > requested.epochs)
    fail("the warm-up must be between 0 and the number of epochs");
  if (starting) checkContinuable(requested, starting->info);
  const ModelInfo* init_info = starting ? &starting->info : nullptr;
  const TrainConfig config = settledConfig(requested, init_info);
  for (const ScanSource* source : {&train_source, &val_source})
    if (!config.residual_offsets.empty() && source->size > 0 &&
        source->residual_form != *config.residual_form)
      fail("the scans were compared by " + describe(source->residual_form) +
           ", the training compares by " + describe(*config.residual_form));
  checkResidualOffsets(config.residual_offsets);
  tuneAllocatorForTensors();
  torch::set_num_threads(resolveThreads(config.threads));
  torch::manual_seed(config.seed);
  const auto start = std::chrono::steady_clock::now();
  TrainReport report;
  report.intensity = *config.intensity;
  report.residual_form = *config.residual_form;
  // Epochs are validated at the threshold the run starts from (the starting model's when
  // fine-tuning); the model written gets the one its validation scans score best at.
  const float epoch_threshold = init_info ? init_info->moving_threshold : 0.5f;
  const int rows = train_source.rows, cols = train_source.columns;
  evaluation::EvalOptions protocol;
  protocol.min_range_m = config.val_min_range_m;
  protocol.max_range_m = config.val_max_range_m;
  std::vector<Sample> train =
      loadSamples(train_source, config, false, protocol, context, "load training scans");
  std::vector<Sample> val =
      loadSamples(val_source, config, true, protocol, context, "load validation scans");
  if (train.empty()) fail("the training sets have no labelled scans");
  if (config.keep_best_epoch && val.empty())
    fail("keeping the best epoch needs validation sets with labelled scans");
  if (config.crop_columns > cols)
    fail("crop wider than the scans (" + std::to_string(cols) + " columns)");
  std::vector<NetworkInput> sample_inputs;
  for (std::size_t k = 0; k < train.size(); k += std::max<std::size_t>(1, train.size() / 50))
    sample_inputs.push_back({train[k].image, train[k].mask, RangeImage()});
  // A starting model's weights expect the inputs scaled as in its own training.
  const Normalization norm =
      init_info ? init_info->normalization : estimateNormalization(sample_inputs);
  if (init_info && (init_info->rows != rows || init_info->columns != cols))
    failInFile(config.init_from, "was trained on " + std::to_string(init_info->rows) + " x " +
                                     std::to_string(init_info->columns) + " scans; these are " +
                                     std::to_string(rows) + " x " + std::to_string(cols));
  normalize(train, norm);
  normalize(val, norm);
  const double load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.train_scans = train.size();
  report.val_scans = val.size();
  const std::size_t set_count = val_source.set_names.size();
  std::vector<std::size_t> scans_of_set(set_count, 0);
  if (set_count > 0)
    for (const auto& s : val) ++scans_of_set.at(s.set);

  MiniNet3D net = starting ? starting->net
                           : MiniNet3D(config.variant,
                                       inputChannels(residualChannels(
                                           config.residual_offsets.size(), *config.residual_form)));
  report.parameters = net->parameterCount();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(config.learning_rate));
  const std::string checkpoint = out_model + ".checkpoint";
  KeptWeights kept;
  WeightAverage& average = kept.average;
  std::mt19937_64 rng(config.seed);
  int first_epoch = 1;
  if (config.resume) {
    const auto continues = [&](const std::string& stored) { return sameTraining(stored, config); };
    if (const auto progress =
            resumeFromCheckpoint(checkpoint, continues, *net, optimizer, kept, rng)) {
      first_epoch = progress->epochs_done + 1;
      // Kept only where it covers this run's last epochs so far: the epoch count may have
      // changed since, and with it which epochs are the last.
      const int averaged_so_far = std::clamp(
          first_epoch - 1 - (config.epochs - config.average_last_epochs), 0, first_epoch - 1);
      if (average.count() != averaged_so_far) average = WeightAverage();
      report.resumed_from_epoch = progress->epochs_done;
      for (const auto& e : progress->history) report.epochs.push_back(epochFromJson(e));
    }
  }
  // A trivial predictor for comparison: everything moving.
  {
    evaluation::Confusion all;
    for (const auto& s : val)
      for (const std::uint8_t moving : s.scored_moving) ++(moving ? all.tp : all.fp);
    report.trivial_val_iou = val.empty() ? 0.0 : all.iou();
  }

  torch::Tensor class_weights = torch::ones({kClasses});
  if (config.class_weighting) {
    double counts[kClasses] = {0, 0};
    for (const auto& s : train)
      for (int c = 0; c < kClasses; ++c) counts[c] += (s.target == c).sum().item<double>();
    const double total = counts[0] + counts[1];
    for (int c = 0; c < kClasses; ++c)
      class_weights[c] = 1.0 / std::sqrt(std::max(counts[c], 1.0) / total);
    class_weights = class_weights / class_weights.mean();
  }
  const std::array<float, 2> weights{class_weights[0].item<float>(),
                                     class_weights[1].item<float>()};
  const double resumed_seconds = report.epochs.empty() ? 0.0 : report.epochs.back().elapsed_seconds;
  net->train();
  const std::size_t crops =
      train.size() * static_cast<std::size_t>(std::max(1, config.crops_per_scan));
  const std::size_t steps =
      (crops + static_cast<std::size_t>(config.batch) - 1) / static_cast<std::size_t>(config.batch);
  // The batch normalizations' statistics over `batches` fresh batches, drawn with random
  // generators of their own: the training's draws (and weights) are those of a run without it,
  // and a resumed run computes the same statistics.
  const auto recalibrate = [&](int batches, std::uint64_t seed) {
    std::mt19937_64 recalibration_rng(seed);
    recalibrateBatchNorm(*net, batches, seed, [&] {
      context.throwIfCancelled();
      std::vector<std::size_t> picks;
      for (int b = 0; b < config.batch; ++b)
        picks.push_back(
            std::uniform_int_distribution<std::size_t>(0, train.size() - 1)(recalibration_rng));
      const Batch batch = drawBatch(train, picks, config, norm, recalibration_rng);
      net->forward(batch.images, batch.masks);
    });
  };
  for (int epoch = first_epoch; epoch <= config.epochs; ++epoch) {
    const auto epoch_start = std::chrono::steady_clock::now();
    std::vector<std::size_t> order(crops);
    for (std::size_t k = 0; k < crops; ++k) order[k] = k % train.size();
    std::shuffle(order.begin(), order.end(), rng);
    double loss_sum = 0.0;
    for (std::size_t step = 0; step < steps; ++step) {
      context.throwIfCancelled();
      for (auto& group : optimizer.param_groups())
        static_cast<torch::optim::AdamOptions&>(group.options())
            .lr(learningRateAt(config, epoch, step, steps));
      std::vector<std::size_t> picks;
      for (std::size_t k = step * static_cast<std::size_t>(config.batch);
           k < std::min(crops, (step + 1) * static_cast<std::size_t>(config.batch)); ++k)
        picks.push_back(order[k]);
      const Batch batch = drawBatch(train, picks, config, norm, rng);
      const torch::Tensor logits = net->forward(batch.images, batch.masks);
      torch::Tensor loss = F::cross_entropy(logits, batch.targets,
                                            F::CrossEntropyFuncOptions()
                                                .ignore_index(kIgnore)
                                                .label_smoothing(config.label_smoothing)
                                                .weight(class_weights));
      if (config.lovasz_weight > 0.0)
        loss = loss + config.lovasz_weight * lovaszSoftmaxLoss(logits, batch.targets, kIgnore);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>();
      context.report(
          "epoch " + std::to_string(epoch) + "/" + std::to_string(config.epochs), step + 1, steps,
          "loss " + std::to_string(loss_sum / static_cast<double>(step + 1)).substr(0, 6));
    }
    EpochReport e;
    e.epoch = epoch;
    e.train_loss = loss_sum / static_cast<double>(steps);
    if (epoch > config.epochs - config.average_last_epochs) average.add(*net);
    if (config.batchnorm_crops > 0)  // whole batches: the crops rounded up to a multiple
      recalibrate((config.batchnorm_crops + config.batch - 1) / config.batch,
                  config.seed + static_cast<std::uint64_t>(epoch));
    if (!val.empty()) {
      const ThresholdConfusions scores = validate(net, val, weights, {epoch_threshold});
      e.val = scoreOf(scores.plain[0]);
      if (set_count > 1) e.val_by_set = scoresBySet(scores, 0, set_count);
    }
    if (config.keep_best_epoch) kept.best.offer(*net, epoch, e.val.iou);
    e.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_start).count();
    const double run_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    e.elapsed_seconds = resumed_seconds + run_seconds;
    report.epochs.push_back(e);
    const double seconds_left =
        (run_seconds - load_seconds) / (epoch - first_epoch + 1) * (config.epochs - epoch);
    context.report(kEpochStage, static_cast<std::size_t>(epoch),
                   static_cast<std::size_t>(config.epochs),
                   epochSummary(e, val.empty(), val_source.set_names, seconds_left));
    writeCheckpoint(checkpoint, *net, optimizer, config.toJson().dump(),
                    {epoch, epochsToJson(report.epochs)}, kept, rng);
  }
  if (average.count() > 0) {
    // The mean weights with statistics of their own, over as many crops as an epoch has.
    average.copyTo(*net);
    recalibrate(static_cast<int>(steps),
                config.seed + static_cast<std::uint64_t>(config.epochs) + 1);
    report.average.epochs = static_cast<int>(average.count());
    if (!val.empty())
      report.average.val = scoreOf(validate(net, val, weights, {epoch_threshold}).plain[0]);
  }
  if (kept.best.epoch() > 0) {
    kept.best.copyTo(*net);
    report.best_epoch.epoch = kept.best.epoch();
    const auto best =
        std::find_if(report.epochs.begin(), report.epochs.end(),
                     [&](const EpochReport& e) { return e.epoch == kept.best.epoch(); });
    report.best_epoch.val = best != report.epochs.end() ? best->val : ValidationScore{};
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  report.moving_threshold = epoch_threshold;
  // Without validation scans both thresholds stay the starting model's.
  std::optional<float> flip_average_threshold =
      init_info ? init_info->flip_average_threshold : std::nullopt;
  report.flip_average_threshold = flip_average_threshold.value_or(epoch_threshold);
  if (!val.empty()) {
    const std::vector<float> grid = thresholdGrid();
    const ThresholdConfusions scores = validate(net, val, weights, grid, &norm);
    std::tie(report.moving_threshold, report.threshold_val) =
        bestThreshold(grid, scores.plain, epoch_threshold);
    const auto chosen = static_cast<std::size_t>(
        std::find(grid.begin(), grid.end(), report.moving_threshold) - grid.begin());
    const std::vector<ValidationScore> by_set = scoresBySet(scores, chosen, set_count);
    for (std::size_t k = 0; k < set_count; ++k)
      report.val_set_scores.push_back({val_source.set_names[k], scans_of_set[k], by_set[k]});
    // Averaged with the mirror image the probabilities are smoother, so the best threshold may
    // lie elsewhere; of equals, the one nearest the plain choice.
    std::tie(report.flip_average_threshold, report.flip_average_threshold_val) =
        bestThreshold(grid, scores.mirror_averaged, report.moving_threshold);
    flip_average_threshold = report.flip_average_threshold;
  }

  ModelInfo info;
  info.moving_threshold = report.moving_threshold;
  info.flip_average_threshold = flip_average_threshold;
  info.variant = config.variant;
  info.rows = rows;
  info.columns = cols;
  info.normalization = norm;
  info.intensity = *config.intensity;
  info.residual_offsets = config.residual_offsets;
  info.residual_form = *config.residual_form;
  info.class_weights = weights;
  info.training = provenance.is_object() ? provenance : nlohmann::json::object();
  info.training.update({{"config", config.toJson()},
                        {"train_scans", train.size()},
                        {"val_scans", val.size()},
                        {"epochs", epochsToJson(report.epochs)},
                        {"parameters", report.parameters},
                        {"seconds", report.seconds},
                        {"trivial_val_iou", report.trivial_val_iou}});
  if (report.average.epochs > 0) info.training["average"] = averageToJson(report.average);
  if (report.best_epoch.epoch > 0) info.training["best_epoch"] = bestEpochToJson(report.best_epoch);
  if (!report.val_set_scores.empty())
    info.training["val_set_scores"] = validationSetsToJson(report.val_set_scores);
  info.training["moving_threshold"] = thresholdToJson(report);
  saveModel(out_model, net, info);
  report.model_training = info.training.dump();
  return report;
}

}  // namespace dynalabel::learning
