#include "core/learning/predictor.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/learning/moving_probability.hpp"
#include "core/learning/network_input.hpp"

namespace dynalabel::learning {

Predictor::Predictor(const std::string& model_path, PredictorOptions options) : options_(options) {
  tuneAllocatorForTensors();
  torch::set_num_threads(resolveThreads(options.threads));
  net_ = loadModel(model_path, info_);
  net_->eval();
}

std::int64_t Predictor::parameters() const {
  return net_->parameterCount();
}

Prediction Predictor::predict(const Scan& scan, const RangeResiduals& residuals) const {
  if (residuals.size() != info_.residual_offsets.size())
    fail("the model compares each scan with " + std::to_string(info_.residual_offsets.size()) +
         " earlier ones; given " + std::to_string(residuals.size()));
  torch::NoGradGuard no_grad;
  const NetworkInput in =
      makeInput(scan, info_.rows, info_.columns, info_.intensity, &info_.normalization, residuals);
  torch::Tensor prob = movingProbability(net_, in.image, in.mask, info_.class_weights,
                                         options_.flip_average ? &info_.normalization : nullptr);
  prob = prob.contiguous();
  const auto p = prob.accessor<float, 2>();
  Prediction out;
  out.labels.assign(scan.size(), label::make(label::kUnlabeled));
  out.probability.assign(scan.size(), 0);
  const RangeImage& px = in.pixels;
  const float threshold = movingThreshold();
  const int static_up_to = staticUpTo(threshold);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i) || scan.ring[i] >= info_.rows || scan.column[i] >= info_.columns)
      continue;
    float moving = p[scan.ring[i]][scan.column[i]];
    if (options_.knn) {
      // Vote among the nearest points (by range) in a window around the point's pixel.
      const float r = scan.range(i);
      std::vector<std::pair<float, float>> near;  // |range difference|, probability
      const int w = options_.knn_window / 2;
      for (int dr = -w; dr <= w; ++dr)
        for (int dc = -w; dc <= w; ++dc) {
          const int rr = scan.ring[i] + dr;
          if (rr < 0 || rr >= px.rows()) continue;
          const int cc = px.wrapColumn(scan.column[i] + dc);
          if (px.empty(rr, cc)) continue;
          const float d = std::abs(px.range(rr, cc) - r);
          if (d < options_.knn_cutoff_m) near.push_back({d, p[rr][cc]});
        }
      const std::size_t k =
          std::min<std::size_t>(near.size(), static_cast<std::size_t>(options_.knn_k));
      if (k > 0) {
        std::partial_sort(near.begin(), near.begin() + static_cast<long>(k), near.end());
        int votes = 0;
        float sum = 0.0f;
        for (std::size_t j = 0; j < k; ++j) {
          votes += near[j].second > threshold ? 1 : 0;
          sum += near[j].second;
        }
        const float mean = sum / static_cast<float>(k);
        moving = 2 * votes > static_cast<int>(k)
                     ? std::max(mean, static_cast<float>(static_up_to + 1) / 255.0f)
                     : std::min(mean, static_cast<float>(static_up_to) / 255.0f);
      }
    }
    const auto quantized =
        static_cast<std::uint8_t>(std::lround(std::clamp(moving, 0.0f, 1.0f) * 255.0f));
    out.probability[i] = quantized;
    out.labels[i] = label::make(quantized > static_up_to ? label::kMoving : label::kStatic);
  }
  return out;
}

}  // namespace dynalabel::learning
