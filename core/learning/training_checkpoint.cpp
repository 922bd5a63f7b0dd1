#include "core/learning/training_checkpoint.hpp"

#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/serialize/archive.h>

#include "core/learning/training_random_state.hpp"

namespace dynalabel::learning {
namespace {

/// Where a run stood before a checkpoint was read into it, to go back to when reading fails.
class FreshStart {
 public:
  FreshStart(const torch::nn::Module& net, const torch::optim::Optimizer& optimizer,
             const KeptWeights& kept, const std::mt19937_64& rng)
      : kept_(kept), rng_(rng) {
    torch::serialize::OutputArchive weights;
    net.save(weights);
    weights.save_to(net_);
    for (const auto& group : optimizer.param_groups()) options_.push_back(group.options().clone());
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    torch_generator_ = generator.get_state();
  }

  void restore(torch::nn::Module& net, torch::optim::Optimizer& optimizer, KeptWeights& kept,
               std::mt19937_64& rng) {
    torch::serialize::InputArchive weights;
    net_.seekg(0);
    weights.load_from(net_);
    net.load(weights);
    optimizer.state().clear();
    for (std::size_t g = 0; g < options_.size(); ++g)
      optimizer.param_groups()[g].set_options(options_[g]->clone());
    kept = kept_;
    rng = rng_;
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(torch_generator_);
  }

 private:
  std::stringstream net_;
  std::vector<std::unique_ptr<torch::optim::OptimizerOptions>> options_;
  KeptWeights kept_;
  std::mt19937_64 rng_;
  torch::Tensor torch_generator_;
};

// The keys of a checkpoint besides the network's own.
constexpr const char* kOptimizerKey = "optimizer";
constexpr const char* kConfigKey = "config";
constexpr const char* kEpochKey = "epoch";
constexpr const char* kHistoryKey = "history";
constexpr const char* kAverageKey = "average";
constexpr const char* kBestEpochKey = "best_epoch";

/// The epochs' reports; an empty list where the checkpoint has none (an older dynalabel's).
nlohmann::json readHistory(torch::serialize::InputArchive& archive) {
  c10::IValue stored;
  if (!archive.try_read(kHistoryKey, stored)) return nlohmann::json::array();
  if (!stored.isString()) throw std::runtime_error("checkpoint history is not text");
  nlohmann::json history = nlohmann::json::parse(stored.toStringRef());
  if (!history.is_array()) throw std::runtime_error("checkpoint history is not a list");
  for (const auto& epoch : history) {
    if (!epoch.is_object()) throw std::runtime_error("checkpoint epoch is not an object");
    // Every field of an epoch's report is a number (null: a NaN, as JSON writes one); one that
    // is not would end the resumed run when its report is read, after the checkpoint was
    // accepted.
    for (const auto& field : epoch)
      if (!field.is_number() && !field.is_null())
        throw std::runtime_error("checkpoint epoch field is not a number");
  }
  return history;
}

}  // namespace

void writeCheckpoint(const std::string& path, const torch::nn::Module& net,
                     const torch::optim::Optimizer& optimizer, const std::string& config_json,
                     const TrainingProgress& progress, const KeptWeights& kept,
                     const std::mt19937_64& rng) {
  torch::serialize::OutputArchive archive;
  net.save(archive);
  torch::serialize::OutputArchive optimizer_state;
  optimizer.save(optimizer_state);
  archive.write(kOptimizerKey, optimizer_state);
  archive.write(kConfigKey, c10::IValue(config_json));
  archive.write(kEpochKey, c10::IValue(static_cast<std::int64_t>(progress.epochs_done)));
  archive.write(kHistoryKey, c10::IValue(progress.history.dump()));
  kept.average.save(archive, kAverageKey);
  kept.best.save(archive, kBestEpochKey);
  saveTrainingRandomState(archive, rng);
  archive.save_to(path + ".tmp");
  std::filesystem::rename(path + ".tmp", path);
}

std::optional<TrainingProgress> resumeFromCheckpoint(
    const std::string& path, const std::function<bool(const std::string&)>& continues,
    torch::nn::Module& net, torch::optim::Optimizer& optimizer, KeptWeights& kept,
    std::mt19937_64& rng) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
    c10::IValue config;
    archive.read(kConfigKey, config);
    if (!config.isString() || !continues(config.toStringRef())) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;  // not a checkpoint at all; nothing was read into the run
  }
  // Kept only for a checkpoint of this training: a copy of the network as large as the model.
  FreshStart fresh(net, optimizer, kept, rng);
  try {
    TrainingProgress progress;
    c10::IValue epoch;
    archive.read(kEpochKey, epoch);
    progress.epochs_done = static_cast<int>(epoch.toInt());
    if (progress.epochs_done < 0) throw std::runtime_error("checkpoint epoch count is negative");
    progress.history = readHistory(archive);
    net.load(archive);
    torch::serialize::InputArchive optimizer_state;
    archive.read(kOptimizerKey, optimizer_state);
    optimizer.load(optimizer_state);
    loadTrainingRandomState(archive, rng);  // an older checkpoint's run draws anew
    kept.average.load(archive, kAverageKey, net);
    kept.best.load(archive, kBestEpochKey, net);  // an older checkpoint's run kept none
    return progress;
  } catch (const std::exception&) {
    fresh.restore(net, optimizer, kept, rng);  // an unreadable checkpoint: start over
    return std::nullopt;
  }
}

}  // namespace dynalabel::learning
