#pragma once
// The weights of the epoch that validated best so far. The validation IoU of a training on
// automatic labels moves by 0.1 and more from one epoch to the next (the starter recipe's: 0.50
// to 0.73 in its early epochs, 0.61 at its end), so the last epoch's weights need not be the ones
// that agree best with the ground truth the validation sets hold. Unlike a weight average these
// are one epoch's weights as they were, the batch normalizations' statistics included.
#include <string>
#include <vector>

#include <torch/nn/module.h>
#include <torch/serialize/archive.h>

namespace dynalabel::learning {

class BestEpoch {
 public:
  /// Keeps the parameters and buffers of `net` as epoch `epoch`'s when `iou` is at least the best
  /// kept so far (of equals, the later, longer trained epoch); true where it kept them. A NaN
  /// (nothing to score) is never kept.
  bool offer(const torch::nn::Module& net, int epoch, double iou);
  /// The epoch kept; 0 before the first is.
  int epoch() const { return epoch_; }
  double iou() const { return iou_; }
  /// Writes the kept weights into `net`, which must have the shape of the offered networks.
  void copyTo(torch::nn::Module& net) const;

  /// For a checkpoint: the epoch, its IoU and its weights, under `key` of `archive`.
  void save(torch::serialize::OutputArchive& archive, const std::string& key) const;
  /// Reads what `save` wrote; false (and nothing kept) where `archive` has none. `net` gives the
  /// shapes to expect; throws std::invalid_argument for others.
  bool load(torch::serialize::InputArchive& archive, const std::string& key,
            const torch::nn::Module& net);

 private:
  std::vector<torch::Tensor> state_;  ///< the parameters, then the buffers
  int epoch_ = 0;
  double iou_ = 0.0;
};

}  // namespace dynalabel::learning
