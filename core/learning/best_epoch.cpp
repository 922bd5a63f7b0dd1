#include "core/learning/best_epoch.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "core/learning/tensor_list_archive.hpp"

namespace dynalabel::learning {
namespace {

std::vector<torch::Tensor> stateOf(const torch::nn::Module& net) {
  std::vector<torch::Tensor> state = net.parameters();
  for (const auto& buffer : net.buffers()) state.push_back(buffer);
  return state;
}

void checkShapes(const std::vector<torch::Tensor>& kept, const std::vector<torch::Tensor>& net) {
  if (kept.size() != net.size())
    throw std::invalid_argument("best epoch: a network of another shape");
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!kept[i].sizes().equals(net[i].sizes()))
      throw std::invalid_argument("best epoch: a network of another shape");
}

}  // namespace

bool BestEpoch::offer(const torch::nn::Module& net, int epoch, double iou) {
  if (std::isnan(iou) || (epoch_ > 0 && iou < iou_)) return false;
  torch::NoGradGuard no_gradients;
  std::vector<torch::Tensor> state;
  for (const auto& t : stateOf(net)) state.push_back(t.detach().clone());
  if (epoch_ > 0) checkShapes(state_, state);
  state_ = std::move(state);
  epoch_ = epoch;
  iou_ = iou;
  return true;
}

void BestEpoch::copyTo(torch::nn::Module& net) const {
  torch::NoGradGuard no_gradients;
  std::vector<torch::Tensor> state = stateOf(net);
  checkShapes(state_, state);
  for (std::size_t i = 0; i < state.size(); ++i) state[i].copy_(state_[i]);
}

void BestEpoch::save(torch::serialize::OutputArchive& archive, const std::string& key) const {
  torch::serialize::OutputArchive best;
  best.write("epoch", c10::IValue(static_cast<std::int64_t>(epoch_)));
  best.write("iou", c10::IValue(iou_));
  writeTensorList(best, state_);
  archive.write(key, best);
}

bool BestEpoch::load(torch::serialize::InputArchive& archive, const std::string& key,
                     const torch::nn::Module& net) {
  state_.clear();
  epoch_ = 0;
  iou_ = 0.0;
  torch::serialize::InputArchive best;
  if (!archive.try_read(key, best)) return false;
  c10::IValue epoch, iou;
  best.read("epoch", epoch);
  best.read("iou", iou);
  if (epoch.toInt() == 0) return true;  // saved before an epoch was kept
  if (epoch.toInt() < 0) throw std::invalid_argument("best epoch: a negative epoch");
  state_ = readTensorList(best, stateOf(net), "best epoch");
  epoch_ = static_cast<int>(epoch.toInt());
  iou_ = iou.toDouble();
  return true;
}

}  // namespace dynalabel::learning
