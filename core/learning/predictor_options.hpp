#pragma once
// How a trained 3D-MiniNet is run (see predictor.hpp), without libtorch's headers.

namespace dynalabel::learning {

struct PredictorOptions {
  int threads = 0;
  bool knn = false;  ///< k-NN post-processing on the 3D points
  int knn_k = 5;
  int knn_window = 5;  ///< pixels around each point searched
  float knn_cutoff_m = 1.0f;
};

}  // namespace dynalabel::learning
