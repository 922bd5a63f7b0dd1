#include "core/learning/validation.hpp"

#include <cmath>

#include "core/learning/moving_probability.hpp"
#include "core/learning/predictor_options.hpp"

namespace dynalabel::learning {

ValidationScore scoreOf(const evaluation::Confusion& c) {
  return {c.iou(), c.precision(), c.recall()};
}

std::vector<evaluation::Confusion> validate(MiniNet3D& net, const std::vector<Sample>& samples,
                                            const std::array<float, 2>& class_weights,
                                            const std::vector<float>& thresholds,
                                            const Normalization* mirror_average) {
  torch::NoGradGuard no_grad;
  net->eval();
  std::vector<int> static_up_to;
  for (const float t : thresholds) static_up_to.push_back(staticUpTo(t));
  std::vector<evaluation::Confusion> out(thresholds.size());
  for (const auto& s : samples) {
    const torch::Tensor stored =
        movingProbability(net, s.floatImage(), s.floatMask(), class_weights, mirror_average)
            .flatten()
            .mul(255.0f)
            .round()
            .to(torch::kInt);
    const auto probability = stored.accessor<std::int32_t, 1>();
    for (std::size_t k = 0; k < s.scored_pixels.size(); ++k) {
      const bool truth = s.scored_moving[k] != 0;
      const int q = probability[s.scored_pixels[k]];
      for (std::size_t t = 0; t < thresholds.size(); ++t) {
        const bool moving = q > static_up_to[t];
        evaluation::Confusion& c = out[t];
        if (moving && truth)
          ++c.tp;
        else if (moving)
          ++c.fp;
        else if (truth)
          ++c.fn;
        else
          ++c.tn;
      }
    }
  }
  net->train();
  return out;
}

std::pair<float, ValidationScore> bestThreshold(MiniNet3D& net, const std::vector<Sample>& val,
                                                const std::array<float, 2>& class_weights,
                                                float usual, const Normalization* mirror_average) {
  std::vector<float> candidates;
  for (int k = 0; k <= 12; ++k) candidates.push_back(0.2f + 0.05f * static_cast<float>(k));
  const auto scores = validate(net, val, class_weights, candidates, mirror_average);
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    const double gain = scores[k].iou() - scores[best].iou();
    if (gain > 1e-9 ||
        (gain > -1e-9 && std::abs(candidates[k] - usual) < std::abs(candidates[best] - usual)))
      best = k;
  }
  return {candidates[best], scoreOf(scores[best])};
}

}  // namespace dynalabel::learning
