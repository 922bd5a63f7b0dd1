#include "core/learning/lovasz_loss.hpp"

namespace dynalabel::learning {

torch::Tensor lovaszJaccardGradient(const torch::Tensor& sorted_truth) {
  const torch::Tensor truth = sorted_truth.to(torch::kFloat);
  const torch::Tensor positives = truth.sum();
  const torch::Tensor intersection = positives - truth.cumsum(0);
  const torch::Tensor union_ = positives + (1.0 - truth).cumsum(0);
  const torch::Tensor jaccard = 1.0 - intersection / union_;
  // Each pixel's step of the loss as the errors grow by it (the first: its own value).
  return torch::cat({jaccard.narrow(0, 0, 1), jaccard.diff()});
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
  torch::Tensor total = logits.sum() * 0.0;  // keeps the graph where nothing counts
  int present = 0;
  for (std::int64_t c = 0; c < classes; ++c) {
    const torch::Tensor truth = (t == c).to(torch::kFloat);
    if (truth.numel() == 0 || truth.sum().item<float>() == 0.0f) continue;
    const torch::Tensor errors = (truth - p.select(1, c)).abs();
    const auto [sorted_errors, order] = errors.sort(0, /*descending=*/true);
    total = total + sorted_errors.dot(lovaszJaccardGradient(truth.index({order})));
    ++present;
  }
  return present == 0 ? total : total / present;
}

}  // namespace dynalabel::learning
