#pragma once
// A list of tensors in a checkpoint's archive, under "0", "1", ...: the weights a training keeps
// beside its network's (weight_average.hpp, best_epoch.hpp).
#include <string>
#include <vector>

#include <torch/serialize/archive.h>

namespace dynalabel::learning {

void writeTensorList(torch::serialize::OutputArchive& archive,
                     const std::vector<torch::Tensor>& tensors);

/// Reads as many tensors as `shapes` has, each of its shape; throws std::invalid_argument
/// ("`what`: a network of another shape") for one of another.
std::vector<torch::Tensor> readTensorList(torch::serialize::InputArchive& archive,
                                          const std::vector<torch::Tensor>& shapes,
                                          const std::string& what);

}  // namespace dynalabel::learning
