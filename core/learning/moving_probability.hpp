#pragma once
// The network's calibrated moving probability over a scan's range image, alone or averaged with
// its mirror image. Validation and inference both compute it here, so a threshold chosen on the
// validation scans holds for the labels inference decides.
#include <array>

#include <torch/torch.h>

#include "core/learning/mininet.hpp"
#include "core/learning/network_input.hpp"

namespace dynalabel::learning {

/// [H, W] probabilities of the moving class for one normalized [C, H, W] image and its [1, H, W]
/// mask, with the training's class weights divided out (see ModelInfo::class_weights). With
/// `mirror_average` (the inputs' normalization, which flipping y needs) the network also sees the
/// scan mirrored (y -> -y, columns reversed, as training's flips showed it) and the two
/// probabilities, the second flipped back, are averaged. Call without gradients, `net` in eval().
torch::Tensor movingProbability(MiniNet3D& net, const torch::Tensor& image,
                                const torch::Tensor& mask,
                                const std::array<float, 2>& class_weights,
                                const Normalization* mirror_average);

/// The same network's probabilities for the scan mirrored, flipped back onto the scan's pixels.
torch::Tensor mirrorProbability(MiniNet3D& net, const torch::Tensor& image,
                                const torch::Tensor& mask,
                                const std::array<float, 2>& class_weights,
                                const Normalization& normalization);

/// The average movingProbability takes of a scan's plain and mirrored probabilities.
torch::Tensor mirrorAveraged(const torch::Tensor& plain, const torch::Tensor& mirrored);

}  // namespace dynalabel::learning
