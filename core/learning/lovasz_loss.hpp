#pragma once
// The Lovász-softmax loss (Berman, Rannen Triki and Blaschko, CVPR 2018): a convex surrogate of
// 1 - IoU per class, so the network is trained on the measure it is scored by rather than on
// per-pixel likelihood alone. Cross-entropy, even class-weighted, rewards confident static
// pixels that IoU does not count; this loss weighs a pixel's error by how much it changes the
// class's IoU, which is what the few per cent of moving points need.
#include <torch/torch.h>

namespace dynalabel::learning {

/// The mean over the classes present in `targets` of the Lovász extension of the Jaccard loss.
/// `logits` [N, C, H, W], `targets` [N, H, W] with class indices, `ignore_index` where no pixel
/// counts. 0 (with a gradient of zeros) when no pixel counts.
torch::Tensor lovaszSoftmaxLoss(const torch::Tensor& logits, const torch::Tensor& targets,
                                std::int64_t ignore_index);

/// The gradient of the Lovász extension of the Jaccard loss at a ground truth sorted by
/// decreasing error (1 where the class is, 0 where not): entry i is how much the Jaccard loss
/// grows when the i-th worst pixel is added to the errors. Sums to the loss of getting all wrong.
/// A [pixels, classes] truth is taken column by column (each sorted by its own errors).
torch::Tensor lovaszJaccardGradient(const torch::Tensor& sorted_truth);

}  // namespace dynalabel::learning
