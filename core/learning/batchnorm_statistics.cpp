#include "core/learning/batchnorm_statistics.hpp"

#include <mutex>
#include <vector>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

namespace dynalabel::learning {
namespace {

/// Puts the normalizations' momenta, the network's mode and torch's random generator back on
/// leaving, however it leaves: the crops drawn here must not change the training's next draws.
class RestoreOnExit {
 public:
  RestoreOnExit(torch::nn::Module& net, std::vector<torch::nn::BatchNorm2dImpl*> norms)
      : net_(net), was_training_(net.is_training()), norms_(std::move(norms)) {
    for (auto* norm : norms_) momenta_.push_back(norm->options.momentum());
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator_state_ = generator.get_state();
  }
  ~RestoreOnExit() {
    for (std::size_t i = 0; i < norms_.size(); ++i) norms_[i]->options.momentum(momenta_[i]);
    net_.train(was_training_);
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(generator_state_);
  }
  RestoreOnExit(const RestoreOnExit&) = delete;
  RestoreOnExit& operator=(const RestoreOnExit&) = delete;

 private:
  torch::nn::Module& net_;
  bool was_training_;
  std::vector<torch::nn::BatchNorm2dImpl*> norms_;
  std::vector<c10::optional<double>> momenta_;
  at::Tensor generator_state_;
};

}  // namespace

void recalibrateBatchNorm(torch::nn::Module& net, int batches, std::uint64_t seed,
                          const std::function<void()>& forward_batch) {
  std::vector<torch::nn::BatchNorm2dImpl*> norms;
  for (const auto& module : net.modules(/*include_self=*/false))
    if (auto* norm = module->as<torch::nn::BatchNorm2dImpl>()) norms.push_back(norm);
  if (norms.empty() || batches <= 0) return;
  RestoreOnExit restore(net, norms);
  {
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_current_seed(seed);
  }
  for (auto* norm : norms) {
    norm->options.momentum(c10::nullopt);  // libtorch then averages the batches cumulatively
    norm->reset_running_stats();
  }
  net.train();
  torch::NoGradGuard no_gradients;
  for (int b = 0; b < batches; ++b) forward_batch();
}

}  // namespace dynalabel::learning
