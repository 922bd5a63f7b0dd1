#include "core/learning/predictor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/learning/knn_vote.hpp"
#include "core/learning/moving_probability.hpp"
#include "core/learning/network_input.hpp"

namespace dynalabel::learning {

Predictor::Predictor(const std::string& model_path, PredictorOptions options) : options_(options) {
  tuneAllocatorForTensors();
  torch::set_num_threads(resolveThreads(options.threads));
  if (options_.knn &&
      (options_.knn_k < 1 || options_.knn_window < 1 || options_.knn_window > kMaxKnnWindow))
    fail("k-NN post-processing needs k >= 1 and a window of 1 to " + std::to_string(kMaxKnnWindow) +
         " pixels");
  net_ = loadModel(model_path, info_);
  net_->eval();
}

std::int64_t Predictor::parameters() const {
  return net_->parameterCount();
}

Prediction Predictor::predict(const Scan& scan, const RangeResiduals& residuals) const {
  const std::size_t channels = residualChannels(info_.residual_offsets.size(), info_.residual_form);
  if (residuals.size() != channels)
    fail("the model compares each scan with " + std::to_string(info_.residual_offsets.size()) +
         " earlier ones (residual form " + toString(info_.residual_form) + ", " +
         std::to_string(channels) + " channels); given " + std::to_string(residuals.size()));
  torch::NoGradGuard no_grad;
  const NetworkInput in =
      makeInput(scan, info_.rows, info_.columns, info_.intensity, &info_.normalization, residuals);
  torch::Tensor prob = movingProbability(net_, in.image, in.mask, info_.class_weights,
                                         options_.flip_average ? &info_.normalization : nullptr);
  prob = prob.contiguous();
  const float* p = prob.data_ptr<float>();
  const auto pixel = [&](std::size_t i) {
    return static_cast<std::size_t>(scan.ring[i]) * static_cast<std::size_t>(info_.columns) +
           static_cast<std::size_t>(scan.column[i]);
  };
  Prediction out;
  out.labels.assign(scan.size(), label::make(label::kUnlabeled));
  out.probability.assign(scan.size(), 0);
  const float threshold = movingThreshold();
  const int static_up_to = staticUpTo(threshold);
  constexpr std::size_t kChunk = 4096;  // points per task
  parallelFor((scan.size() + kChunk - 1) / kChunk, options_.threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(scan.size(), (chunk + 1) * kChunk);
    for (std::size_t i = chunk * kChunk; i < end; ++i) {
      if (!scan.hasReturn(i) || scan.ring[i] >= info_.rows || scan.column[i] >= info_.columns)
        continue;
      float moving = p[pixel(i)];
      if (options_.knn) {
        std::array<std::int32_t, kMaxKnnVoters> voters;
        const int count = knnVoters(in.pixels, scan.ring[i], scan.column[i], scan.range(i),
                                    options_, voters.data());
        moving = knnVote(p, voters.data(), count, moving, threshold, static_up_to);
      }
      const std::uint8_t quantized = storedProbability(moving);
      out.probability[i] = quantized;
      out.labels[i] = label::make(quantized > static_up_to ? label::kMoving : label::kStatic);
    }
  });
  return out;
}

}  // namespace dynalabel::learning
