#pragma once
// What a training starts from: the model it continues (TrainConfig::init_from), read once and
// checked against the training's settings, and the settings it leaves to that model or to the
// fresh training's defaults. The pipeline needs the residual form before it reads any scan, the
// trainer needs the weights: both take them from one reading of the file.
#include <optional>

#include "core/learning/model_file.hpp"
#include "core/learning/trainer.hpp"

namespace dynalabel::learning {

/// The model a training continues, as read from its file.
struct StartingModel {
  ModelInfo info;
  MiniNet3D net{nullptr};
};

/// Reads `config.init_from` (nullopt when it is empty). Throws Error naming the file when it is
/// no model, or one the training cannot continue: another variant or residual offsets, or an
/// intensity encoding or residual form other than one `config` names.
std::optional<StartingModel> readStartingModel(const TrainConfig& config);

/// The same checks for a model already read.
void checkContinuable(const TrainConfig& config, const ModelInfo& starting);

/// `config` with its intensity encoding and residual form set: its own, else the starting
/// model's (null for a fresh training), else kFreshTrainingIntensity / kFreshTrainingResidualForm.
TrainConfig settledConfig(TrainConfig config, const ModelInfo* starting);

}  // namespace dynalabel::learning
