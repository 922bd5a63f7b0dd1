#include "core/learning/training_random_state.hpp"

#include <mutex>
#include <sstream>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

namespace dynalabel::learning {
namespace {
constexpr const char* kDrawsKey = "training_draws";
constexpr const char* kTorchKey = "torch_generator";
}  // namespace

void saveTrainingRandomState(torch::serialize::OutputArchive& archive, const std::mt19937_64& rng) {
  std::ostringstream draws;
  draws << rng;  // the standard's text form of the whole engine state
  archive.write(kDrawsKey, c10::IValue(draws.str()));
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(generator.mutex());
  archive.write(kTorchKey, generator.get_state(), /*is_buffer=*/true);
}

bool loadTrainingRandomState(torch::serialize::InputArchive& archive, std::mt19937_64& rng) {
  c10::IValue draws;
  torch::Tensor torch_state;
  if (!archive.try_read(kDrawsKey, draws) || !draws.isString() ||
      !archive.try_read(kTorchKey, torch_state, /*is_buffer=*/true))
    return false;
  std::mt19937_64 restored;
  std::istringstream text(draws.toStringRef());
  if (!(text >> restored)) return false;
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  std::lock_guard<std::mutex> lock(generator.mutex());
  try {
    generator.set_state(torch_state);
  } catch (const c10::Error&) {
    return false;  // not a CPU generator's state
  }
  rng = restored;
  return true;
}

}  // namespace dynalabel::learning
