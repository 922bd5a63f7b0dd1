#pragma once
// How a trained 3D-MiniNet is run (see predictor.hpp), without libtorch's headers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace dynalabel::learning {

/// A point is moving when its calibrated moving probability is above a threshold, decided on the
/// probability as stored (x 255) so that labels and stored probabilities never disagree: this is
/// the largest stored value still static. Training validates and inference labels by it alike.
inline int staticUpTo(float threshold) {
  return static_cast<int>(std::floor(std::clamp(threshold, 0.0f, 1.0f) * 255.0f));
}

/// A moving probability as stored (x 255, rounded); labels are decided on this value.
inline std::uint8_t storedProbability(float probability) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(probability, 0.0f, 1.0f) * 255.0f));
}

struct PredictorOptions {
  int threads = 0;
  /// The operating point (lower finds more moving points and flags more static ones); unset:
  /// the model's own, chosen on its validation scans when it was trained (0.5 for older files).
  std::optional<float> moving_threshold;
  /// Also runs the network on the scan's mirror image (y -> -y, columns reversed) and averages
  /// the two probabilities: 1.7 times the time, less variance where a model learnt with flips.
  bool flip_average = false;
  /// k-NN post-processing on the 3D points (knn_vote.hpp): 0.01-0.05 IoU more on every sequence
  /// measured, about 15 ms more per OS1-64 scan on 2 cores.
  bool knn = true;
  int knn_k = 5;
  int knn_window = 5;  ///< pixels around each point searched
  float knn_cutoff_m = 1.0f;
};

}  // namespace dynalabel::learning
