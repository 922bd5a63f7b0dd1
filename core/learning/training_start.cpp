#include "core/learning/training_start.hpp"

#include <string>

#include "core/common/error.hpp"

namespace dynalabel::learning {
namespace {

/// Refuses a setting `config` names that differs from the one the starting model was trained
/// with: its weights expect their inputs made as in its own training.
template <typename Setting>
void refuseOther(const std::optional<Setting>& own, Setting starting, const std::string& path,
                 const std::string& trained_with, const char* option) {
  if (own && *own != starting)
    failInFile(path, trained_with + "; fine-tuning it needs the same (" + option + " " +
                         toString(starting) + ")");
}

template <typename Setting>
Setting settled(const std::optional<Setting>& own, const Setting* starting, Setting fresh) {
  if (own) return *own;
  return starting ? *starting : fresh;
}

}  // namespace

void checkContinuable(const TrainConfig& config, const ModelInfo& starting) {
  const std::string& path = config.init_from;
  if (starting.variant != config.variant)
    failInFile(path, "is a '" + toString(starting.variant) + "' model; the training is for '" +
                         toString(config.variant) + "'");
  refuseOther(config.intensity, starting.intensity, path,
              "was trained on " + toString(starting.intensity) + " intensity", "--intensity");
  if (starting.residual_offsets != config.residual_offsets)
    failInFile(path, "compares each scan with " + std::to_string(starting.residual_offsets.size()) +
                         " earlier ones at other offsets; fine-tuning it needs the same residual "
                         "offsets");
  if (!starting.residual_offsets.empty())
    refuseOther(config.residual_form, starting.residual_form, path,
                "compares scans by " + describe(starting.residual_form), "--residual-form");
}

std::optional<StartingModel> readStartingModel(const TrainConfig& config) {
  if (config.init_from.empty()) return std::nullopt;
  StartingModel starting;
  starting.net = loadModel(config.init_from, starting.info);
  checkContinuable(config, starting.info);
  return starting;
}

TrainConfig settledConfig(TrainConfig config, const ModelInfo* starting) {
  config.intensity =
      settled(config.intensity, starting ? &starting->intensity : nullptr, kFreshTrainingIntensity);
  config.residual_form =
      settled(config.residual_form, starting ? &starting->residual_form : nullptr,
              kFreshTrainingResidualForm);
  return config;
}

}  // namespace dynalabel::learning
