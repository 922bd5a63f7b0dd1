#include "core/learning/moving_probability.hpp"

#include "core/learning/model_file.hpp"

namespace dynalabel::learning {

namespace {

torch::Tensor probabilityAlone(MiniNet3D& net, const torch::Tensor& image,
                               const torch::Tensor& mask,
                               const std::array<float, 2>& class_weights) {
  return torch::softmax(
      calibratedLogits(net->forward(image.unsqueeze(0), mask.unsqueeze(0)), class_weights),
      1)[0][1];
}

}  // namespace

torch::Tensor movingProbability(MiniNet3D& net, const torch::Tensor& image,
                                const torch::Tensor& mask,
                                const std::array<float, 2>& class_weights,
                                const Normalization* mirror_average) {
  const torch::Tensor probability = probabilityAlone(net, image, mask, class_weights);
  if (mirror_average == nullptr) return probability;
  return mirrorAveraged(probability,
                        mirrorProbability(net, image, mask, class_weights, *mirror_average));
}

torch::Tensor mirrorProbability(MiniNet3D& net, const torch::Tensor& image,
                                const torch::Tensor& mask,
                                const std::array<float, 2>& class_weights,
                                const Normalization& normalization) {
  // flipHorizontally flips into new tensors, so the caller's stay as they are; there is no target.
  torch::Tensor mirrored = image, mirrored_mask = mask, no_target = torch::empty({0}, torch::kLong);
  flipHorizontally(mirrored, mirrored_mask, no_target, normalization);
  return probabilityAlone(net, mirrored, mirrored_mask, class_weights).flip({-1});
}

torch::Tensor mirrorAveraged(const torch::Tensor& plain, const torch::Tensor& mirrored) {
  return 0.5 * (plain + mirrored);
}

}  // namespace dynalabel::learning
