#pragma once
// Where a training's random draws stand: its own generator (which scans, crops, flips and
// augmentations) and torch's (the emptied pixels, dropout). A checkpoint keeps both, so a run
// that was interrupted and resumed draws what it would have drawn without the interruption and
// ends with the same weights.
#include <random>

#include <torch/serialize/archive.h>

namespace dynalabel::learning {

/// Writes the state of `rng` and of torch's default CPU generator into `archive`.
void saveTrainingRandomState(torch::serialize::OutputArchive& archive, const std::mt19937_64& rng);

/// Puts back what saveTrainingRandomState wrote; false, and nothing changed, where `archive` has
/// none (a checkpoint of an older dynalabel) or it cannot be read.
bool loadTrainingRandomState(torch::serialize::InputArchive& archive, std::mt19937_64& rng);

}  // namespace dynalabel::learning
