#include "core/learning/weight_average.hpp"

#include <stdexcept>
#include <string>

#include <torch/torch.h>

#include "core/learning/tensor_list_archive.hpp"

namespace dynalabel::learning {

void WeightAverage::add(const torch::nn::Module& net) {
  torch::NoGradGuard no_gradients;
  const std::vector<torch::Tensor> parameters = net.parameters();
  if (count_ == 0) {
    mean_.clear();
    for (const auto& p : parameters) mean_.push_back(p.detach().clone());
    count_ = 1;
    return;
  }
  if (parameters.size() != mean_.size())
    throw std::invalid_argument("weight average: a network of another shape");
  ++count_;
  // A running mean, so a resumed training adds to the mean it left off with.
  for (std::size_t i = 0; i < mean_.size(); ++i)
    mean_[i].add_((parameters[i].detach() - mean_[i]) / static_cast<double>(count_));
}

void WeightAverage::copyTo(torch::nn::Module& net) const {
  torch::NoGradGuard no_gradients;
  std::vector<torch::Tensor> parameters = net.parameters();
  if (parameters.size() != mean_.size())
    throw std::invalid_argument("weight average: a network of another shape");
  for (std::size_t i = 0; i < mean_.size(); ++i) parameters[i].copy_(mean_[i]);
}

void WeightAverage::save(torch::serialize::OutputArchive& archive, const std::string& key) const {
  torch::serialize::OutputArchive average;
  average.write("count", c10::IValue(count_));
  writeTensorList(average, mean_);
  archive.write(key, average);
}

bool WeightAverage::load(torch::serialize::InputArchive& archive, const std::string& key,
                         const torch::nn::Module& net) {
  mean_.clear();
  count_ = 0;
  torch::serialize::InputArchive average;
  if (!archive.try_read(key, average)) return false;
  c10::IValue count;
  average.read("count", count);
  if (count.toInt() == 0) return true;  // saved before the first epoch averaged
  mean_ = readTensorList(average, net.parameters(), "weight average");
  count_ = count.toInt();
  return true;
}

}  // namespace dynalabel::learning
