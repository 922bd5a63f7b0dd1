#include "core/learning/tensor_list_archive.hpp"

#include <stdexcept>

namespace dynalabel::learning {

void writeTensorList(torch::serialize::OutputArchive& archive,
                     const std::vector<torch::Tensor>& tensors) {
  for (std::size_t i = 0; i < tensors.size(); ++i) archive.write(std::to_string(i), tensors[i]);
}

std::vector<torch::Tensor> readTensorList(torch::serialize::InputArchive& archive,
                                          const std::vector<torch::Tensor>& shapes,
                                          const std::string& what) {
  std::vector<torch::Tensor> tensors;
  for (const auto& shape : shapes) {
    torch::Tensor t;
    archive.read(std::to_string(tensors.size()), t);
    if (!t.sizes().equals(shape.sizes()))
      throw std::invalid_argument(what + ": a network of another shape");
    tensors.push_back(t);
  }
  return tensors;
}

}  // namespace dynalabel::learning
