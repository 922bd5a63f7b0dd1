#pragma once
// A trained 3D-MiniNet on disk: the weights and, in the same file, what the network needs to be
// used again (variant, input size, normalization) and how it was trained.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/learning/mininet.hpp"
#include "core/learning/network_input.hpp"

namespace dynalabel::learning {

struct ModelInfo {
  Variant variant = Variant::Small;
  int rows = 64;
  int columns = 2048;
  Normalization normalization;
  /// How the intensity channel was fed in training (files without the entry: raw).
  IntensityEncoding intensity = IntensityEncoding::Raw;
  /// The earlier scans each scan is compared with, as how many scans before it (one residual
  /// channel each, see range_residual.hpp); empty: the scan alone (files without the entry).
  std::vector<int> residual_offsets;
  /// How the residuals compare a point with the earlier scan (files without the entry: Pixel).
  ResidualForm residual_form = ResidualForm::Pixel;
  int inputChannels() const {
    return learning::inputChannels(residualChannels(residual_offsets.size(), residual_form));
  }
  /// Class weights of the training loss (static, moving). A weighted loss trains the network to
  /// output posteriors scaled by them; dividing them out again gives calibrated probabilities.
  std::array<float, 2> class_weights{1.0f, 1.0f};
  /// Moving above this calibrated probability (see staticUpTo): the threshold that scored best on
  /// the training's validation scans; 0.5 for files trained without validation or before it.
  float moving_threshold = 0.5f;
  /// The same, chosen with the validation scans averaged with their mirror images (as
  /// PredictorOptions::flip_average labels); unset in files from before it, and in those trained
  /// without validation from scratch or from a file without it: there the mirror average decides
  /// at moving_threshold.
  std::optional<float> flip_average_threshold;
  /// The threshold labels are decided at, with or without the mirror average.
  float thresholdFor(bool flip_average) const {
    return flip_average ? flip_average_threshold.value_or(moving_threshold) : moving_threshold;
  }
  nlohmann::json training = nlohmann::json::object();  ///< sets, parameters, metrics
};

/// Logits [B, 2, ...] with the training's class weights divided out (see ModelInfo).
torch::Tensor calibratedLogits(const torch::Tensor& logits, const std::array<float, 2>& weights);

void saveModel(const std::string& path, MiniNet3D& net, const ModelInfo& info);
/// Throws Error naming the file when it is missing, not a dynalabel model, or its weights do not
/// fit the variant it claims.
MiniNet3D loadModel(const std::string& path, ModelInfo& info);

/// Keeps freed large buffers in the process instead of returning them to the system after every
/// layer: on CPUs this halves the time of a forward pass (page faults otherwise dominate).
void tuneAllocatorForTensors();

}  // namespace dynalabel::learning
