// The Lovász-softmax loss: at certain predictions it is 1 - IoU per class, it ignores what
// does not count, and its gradient lowers it.
#include <gtest/gtest.h>

#include "core/learning/lovasz_loss.hpp"

namespace dynalabel::learning {
namespace {

constexpr std::int64_t kIgnored = -100;

/// Logits [1, 2, 1, W] that predict `predicted` (0 or 1 per pixel) with near certainty.
torch::Tensor certainLogits(const std::vector<int>& predicted) {
  torch::Tensor logits = torch::zeros({1, 2, 1, static_cast<std::int64_t>(predicted.size())});
  for (std::size_t i = 0; i < predicted.size(); ++i)
    logits[0][predicted[i]][0][static_cast<std::int64_t>(i)] = 30.0;
  return logits;
}

torch::Tensor targetsOf(const std::vector<std::int64_t>& classes) {
  return torch::tensor(classes, torch::kLong).reshape({1, 1, -1});
}

/// The loss of predicting `predicted` with near certainty where the truth is `truth`.
double lossOf(const std::vector<int>& predicted, const std::vector<std::int64_t>& truth) {
  return lovaszSoftmaxLoss(certainLogits(predicted), targetsOf(truth), kIgnored).item<double>();
}

TEST(LovaszLoss, TheGradientAtASortedTruthSumsToTheLossOfAllWrong) {
  const torch::Tensor g = lovaszJaccardGradient(torch::tensor({1, 0, 1, 1, 0}));
  EXPECT_NEAR(g.sum().item<double>(), 1.0, 1e-6);
  // The worst pixel a moving one: one of three missed, Jaccard loss 1/3.
  EXPECT_NEAR(g[0].item<double>(), 1.0 / 3.0, 1e-6);
  // Then a static one called moving: 1 - 2/4 after 1 - 2/3.
  EXPECT_NEAR(g[1].item<double>(), 0.5 - 1.0 / 3.0, 1e-6);
}

TEST(LovaszLoss, ATruthOfSeveralClassesIsTakenColumnByColumn) {
  const torch::Tensor a = torch::tensor({1, 0, 1, 1, 0}), b = torch::tensor({0, 0, 1, 0, 1});
  const torch::Tensor both = lovaszJaccardGradient(torch::stack({a, b}, 1));
  ASSERT_EQ(both.sizes(), (std::vector<std::int64_t>{5, 2}));
  EXPECT_TRUE(torch::allclose(both.select(1, 0), lovaszJaccardGradient(a)));
  EXPECT_TRUE(torch::allclose(both.select(1, 1), lovaszJaccardGradient(b)));
}

TEST(LovaszLoss, AtCertainPredictionsItIsOneMinusTheMeanIoUOfTheClassesPresent) {
  // Truth moving, moving, static x3; predicted moving, static, moving, static, static.
  // Moving: 1 hit, 1 false, 1 missed: IoU 1/3. Static: 2 of 4: IoU 1/2.
  EXPECT_NEAR(lossOf({1, 0, 1, 0, 0}, {1, 1, 0, 0, 0}), 1.0 - (1.0 / 3.0 + 0.5) / 2.0, 1e-4);
  // All right: nothing lost; all wrong: everything.
  EXPECT_NEAR(lossOf({1, 1, 0, 0, 0}, {1, 1, 0, 0, 0}), 0.0, 1e-4);
  EXPECT_NEAR(lossOf({0, 0, 1, 1, 1}, {1, 1, 0, 0, 0}), 1.0, 1e-4);
  // Three classes, each its own IoU: 1/2, 1/2 and 0 of none found.
  torch::Tensor logits = torch::zeros({1, 3, 1, 4});
  const std::vector<int> predicted = {0, 1, 1, 0};
  for (std::int64_t i = 0; i < 4; ++i)
    logits[0][predicted[static_cast<std::size_t>(i)]][0][i] = 30.0;
  EXPECT_NEAR(lovaszSoftmaxLoss(logits, targetsOf({0, 1, 2, 2}), kIgnored).item<double>(),
              1.0 - (0.5 + 0.5 + 0.0) / 3.0, 1e-4);
}

TEST(LovaszLoss, IgnoredPixelsAndAbsentClassesDoNotCount) {
  // The two wrong pixels ignored: what is left is right.
  EXPECT_NEAR(lossOf({1, 0, 1, 0, 0}, {1, kIgnored, kIgnored, 0, 0}), 0.0, 1e-4);
  // No moving pixel: only static counts (3 of 5 static pixels found, IoU 3/5).
  EXPECT_NEAR(lossOf({1, 0, 1, 0, 0}, {0, 0, 0, 0, 0}), 0.4, 1e-4);
  // Nothing counts: zero, and still a graph to call backward on.
  torch::Tensor logits = torch::zeros({1, 2, 1, 3}, torch::requires_grad());
  const torch::Tensor none =
      lovaszSoftmaxLoss(logits, targetsOf({kIgnored, kIgnored, kIgnored}), kIgnored);
  EXPECT_EQ(none.item<double>(), 0.0);
  none.backward();
  EXPECT_TRUE(torch::equal(logits.grad(), torch::zeros_like(logits)));
}

TEST(LovaszLoss, ItsGradientTakesTheLogitsTowardsTheTruth) {
  const torch::Tensor targets = targetsOf({1, 1, 0, 0, 0, 0});
  torch::Tensor logits = torch::zeros({1, 2, 1, 6}, torch::requires_grad());
  double before = 0.0;
  for (int step = 0; step < 20; ++step) {
    const torch::Tensor loss = lovaszSoftmaxLoss(logits, targets, kIgnored);
    if (step == 0) before = loss.item<double>();
    if (logits.grad().defined()) logits.grad().zero_();
    loss.backward();
    torch::NoGradGuard no_grad;
    logits -= 5.0 * logits.grad();
  }
  const double after = lovaszSoftmaxLoss(logits, targets, kIgnored).item<double>();
  EXPECT_LT(after, 0.5 * before);
  // Every pixel now leans to its class.
  const torch::Tensor predicted = logits.detach().argmax(1).reshape({-1});
  EXPECT_TRUE(torch::equal(predicted, targets.reshape({-1})));
}

}  // namespace
}  // namespace dynalabel::learning
