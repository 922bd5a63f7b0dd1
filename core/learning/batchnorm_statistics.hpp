#pragma once
// Batch normalization's running statistics, recomputed ("precise BatchNorm", Wu & Johnson 2021).
// During training each normalization keeps an exponential average of its batches' mean and
// variance with momentum 0.1, so at any moment it describes the last ten or so batches: with a
// batch of three crops drawn from many different scenes, the statistics the network is validated
// and saved with depend on which scenes happened to come last.
#include <cstdint>
#include <functional>

#include <torch/nn/module.h>

namespace dynalabel::learning {

/// Replaces the running mean and variance of every BatchNorm2d in `net` by their plain averages
/// over `batches` calls of `forward_batch` (which runs one forward pass of `net`), in training
/// mode and without gradients. What `forward_batch` draws from torch's random generator comes
/// from `seed`, so the statistics do not depend on what was drawn before (a resumed training
/// gets the same ones). The weights are untouched; the normalizations' momentum, the network's
/// training mode and torch's random generator are as before afterwards, also when
/// `forward_batch` throws.
void recalibrateBatchNorm(torch::nn::Module& net, int batches, std::uint64_t seed,
                          const std::function<void()>& forward_batch);

}  // namespace dynalabel::learning
