#pragma once
// A training's checkpoint: what a run interrupted after an epoch needs to go on as if it had not
// been (the network, the optimizer, the weight average and the best epoch's weights, both random
// generators, the epochs so far). It is written to a temporary file and renamed, so a run killed
// while writing leaves the checkpoint before it whole. It is read all or nothing: a file that
// fails partway through (another build's network, an older dynalabel's keys) leaves the run's
// fresh start as it was, so the run starts over as if there had been no checkpoint.
#include <functional>
#include <optional>
#include <random>
#include <string>

#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>
#include <nlohmann/json.hpp>

#include "core/learning/best_epoch.hpp"
#include "core/learning/weight_average.hpp"

namespace dynalabel::learning {

/// How far the run had come.
struct TrainingProgress {
  int epochs_done = 0;
  nlohmann::json history = nlohmann::json::array();  ///< the epochs' reports, one object each
};

/// The weights a run keeps beside its network's, to choose the model it writes from.
struct KeptWeights {
  WeightAverage average;
  BestEpoch best;
};

/// Writes the checkpoint of a run of `config_json` to `path` (through `path`.tmp).
void writeCheckpoint(const std::string& path, const torch::nn::Module& net,
                     const torch::optim::Optimizer& optimizer, const std::string& config_json,
                     const TrainingProgress& progress, const KeptWeights& kept,
                     const std::mt19937_64& rng);

/// Continues from the checkpoint at `path` where `continues` accepts the configuration it was
/// written with: loads `net`, `optimizer`, `kept`, `rng` and torch's default generator (the
/// generators only where the checkpoint holds them) and returns how far the run had come.
/// Returns nothing, with all of them as they were, where there is no checkpoint, it is another
/// training's, or it cannot be read, also when that shows partway through. `optimizer` has not
/// stepped yet (its state is empty).
std::optional<TrainingProgress> resumeFromCheckpoint(
    const std::string& path, const std::function<bool(const std::string&)>& continues,
    torch::nn::Module& net, torch::optim::Optimizer& optimizer, KeptWeights& kept,
    std::mt19937_64& rng);

}  // namespace dynalabel::learning
