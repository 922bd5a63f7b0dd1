#include "core/learning/moving_probability.hpp"

#include "core/learning/model_file.hpp"

namespace dynalabel::learning {

torch::Tensor movingProbability(MiniNet3D& net, const torch::Tensor& image,
                                const torch::Tensor& mask,
                                const std::array<float, 2>& class_weights,
                                const Normalization* mirror_average) {
  const auto alone = [&](const torch::Tensor& im, const torch::Tensor& m) {
    return torch::softmax(
        calibratedLogits(net->forward(im.unsqueeze(0), m.unsqueeze(0)), class_weights), 1)[0][1];
  };
  torch::Tensor probability = alone(image, mask);
  if (mirror_average == nullptr) return probability;
  // flipHorizontally flips into new tensors, so the caller's stay as they are; there is no target.
  torch::Tensor mirrored = image, mirrored_mask = mask, no_target = torch::empty({0}, torch::kLong);
  flipHorizontally(mirrored, mirrored_mask, no_target, *mirror_average);
  return 0.5 * (probability + alone(mirrored, mirrored_mask).flip({-1}));
}

}  // namespace dynalabel::learning
