#include "core/learning/lovasz_loss.hpp"

namespace dynalabel::learning {

torch::Tensor lovaszJaccardGradient(const torch::Tensor& sorted_truth) {
  const torch::Tensor truth = sorted_truth.to(torch::kFloat);
  const torch::Tensor positives = truth.sum(0);
  const torch::Tensor intersection = positives - truth.cumsum(0);
  const torch::Tensor union_ = positives + (1.0 - truth).cumsum(0);
  const torch::Tensor jaccard = 1.0 - intersection / union_;
  // Each pixel's step of the loss as the errors grow by it (the first: its own value).
  return torch::cat({jaccard.narrow(0, 0, 1), jaccard.diff(1, 0)});
}

torch::Tensor lovaszSoftmaxLoss(const torch::Tensor& logits, const torch::Tensor& targets,
                                std::int64_t ignore_index) {
  const std::int64_t classes = logits.size(1);
  const torch::Tensor probabilities =
      torch::softmax(logits, 1).permute({0, 2, 3, 1}).reshape({-1, classes});
  const torch::Tensor flat_targets = targets.reshape({-1});
  const torch::Tensor counted = flat_targets != ignore_index;
  const torch::Tensor p = probabilities.index({counted});
  const torch::Tensor t = flat_targets.index({counted});
  if (t.numel() == 0) return logits.sum() * 0.0;  // keeps the graph where nothing counts
  // All classes at once, one column each: [pixels, classes].
  const torch::Tensor truth =
      (t.unsqueeze(1) == torch::arange(classes, t.options()).unsqueeze(0)).to(torch::kFloat);
  const auto [sorted_errors, order] = (truth - p).abs().sort(0, /*descending=*/true);
  const torch::Tensor per_class =
      (sorted_errors * lovaszJaccardGradient(truth.gather(0, order))).sum(0);
  // Classes absent from the counted pixels do not count (their IoU is not defined).
  const torch::Tensor present = (truth.sum(0) > 0).to(torch::kFloat);
  return (per_class * present).sum() / present.sum().clamp_min(1.0);
}

}  // namespace dynalabel::learning
