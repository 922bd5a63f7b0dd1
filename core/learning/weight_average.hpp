#pragma once
// The mean of a network's weights over the last epochs of a training ("stochastic weight
// averaging", Izmailov et al. 2018). Late in a training the weights still move from one side of a
// wide minimum to another with each epoch's last batches; their mean lies nearer its middle, so
// the model written does not depend on which epoch came last. The batch normalizations'
// statistics belong to no epoch's weights then and must be recomputed for the mean
// (batchnorm_statistics.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include <torch/nn/module.h>
#include <torch/serialize/archive.h>

namespace dynalabel::learning {

class WeightAverage {
 public:
  /// Adds the current parameters of `net` (not its buffers) to the mean, with equal weight.
  void add(const torch::nn::Module& net);
  /// How many states the mean is over; 0 before the first `add`.
  std::int64_t count() const { return count_; }
  /// Writes the mean into the parameters of `net`, which must have the shape of the added
  /// networks. Its buffers (batch normalizations' statistics) are left as they were.
  void copyTo(torch::nn::Module& net) const;

  /// For a checkpoint: the count and the mean, under `key` of `archive`.
  void save(torch::serialize::OutputArchive& archive, const std::string& key) const;
  /// Reads what `save` wrote; false (and an empty mean) where `archive` has none. `net` gives the
  /// shapes to expect.
  bool load(torch::serialize::InputArchive& archive, const std::string& key,
            const torch::nn::Module& net);

 private:
  std::vector<torch::Tensor> mean_;
  std::int64_t count_ = 0;
};

}  // namespace dynalabel::learning
