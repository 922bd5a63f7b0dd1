#pragma once
// Running a trained 3D-MiniNet on scans: moving/static per point with its probability; points
// hidden behind a closer point of the same pixel take that pixel's prediction, unless the k-NN
// post-processing (range-image neighbourhood, as in RangeNet++) is on, which also cleans edges.
#include <memory>
#include <string>
#include <vector>

#include "core/learning/model_file.hpp"
#include "core/learning/predictor_options.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::learning {

struct Prediction {
  Labels labels;                          ///< 251 moving, 9 static, 0 no return
  std::vector<std::uint8_t> probability;  ///< moving probability x 255 per point
};

class Predictor {
 public:
  Predictor(const std::string& model_path, PredictorOptions options = {});
  /// `residuals`: the scan's against the earlier scans of the model's residual offsets (see
  /// SequenceResiduals); throws Error when their number is not the model's.
  Prediction predict(const Scan& scan, const RangeResiduals& residuals = {}) const;
  const ModelInfo& info() const { return info_; }
  /// The threshold it decides at: the options' when given, else the model's own (its mirror
  /// average's with PredictorOptions::flip_average, see ModelInfo::thresholdFor).
  float movingThreshold() const {
    return options_.moving_threshold.value_or(info_.thresholdFor(options_.flip_average));
  }
  std::int64_t parameters() const;

 private:
  ModelInfo info_;
  PredictorOptions options_;
  mutable MiniNet3D net_{nullptr};
};

}  // namespace dynalabel::learning
