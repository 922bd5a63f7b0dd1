// The best epoch's weights: kept as they were, buffers included, and through a checkpoint.
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/learning/best_epoch.hpp"
#include "tests/support/filled_network.hpp"

namespace dynalabel::learning {
namespace {

using test::filledNetwork;

/// Whether every parameter and floating-point buffer of `net` is `value`.
bool holds(const torch::nn::Module& net, float value) {
  for (const auto& p : net.parameters())
    if (!torch::equal(p, torch::full_like(p, value))) return false;
  for (const auto& b : net.buffers())
    if (b.is_floating_point() && !torch::equal(b, torch::full_like(b, value))) return false;
  return true;
}

TEST(BestEpoch, KeepsTheWeightsAndStatisticsOfTheBestScoreTheLaterOfEquals) {
  BestEpoch best;
  EXPECT_EQ(best.epoch(), 0);
  torch::nn::Sequential net = filledNetwork(1.0f);
  EXPECT_TRUE(best.offer(*net, 1, 0.4));
  EXPECT_TRUE(best.offer(*filledNetwork(2.0f), 2, 0.6));
  EXPECT_FALSE(best.offer(*filledNetwork(3.0f), 3, 0.5));
  EXPECT_TRUE(best.offer(*filledNetwork(4.0f), 4, 0.6));  // as good, and trained longer
  EXPECT_FALSE(best.offer(*filledNetwork(5.0f), 5, std::nan("")));
  EXPECT_EQ(best.epoch(), 4);
  EXPECT_EQ(best.iou(), 0.6);
  // What was kept is a copy: the network training on does not change it.
  torch::nn::Sequential trained_on = filledNetwork(6.0f);
  best.offer(*trained_on, 6, 0.9);
  {
    torch::NoGradGuard no_gradients;
    for (auto& p : trained_on->parameters()) p.fill_(7.0f);
  }
  torch::nn::Sequential target = filledNetwork(-1.0f);
  best.copyTo(*target);
  EXPECT_TRUE(holds(*target, 6.0f));  // the batch normalizations' statistics too

  torch::nn::Sequential wider(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 3, 1)));
  EXPECT_THROW(best.copyTo(*wider), std::invalid_argument);
  EXPECT_THROW(best.offer(*wider, 7, 1.0), std::invalid_argument);
}

TEST(BestEpoch, ReadsBackWhatACheckpointHoldsAndNothingWhereItHoldsNone) {
  BestEpoch best;
  best.offer(*filledNetwork(3.0f), 5, 0.7);
  torch::serialize::OutputArchive out;
  best.save(out, "best_epoch");
  out.write("epoch", c10::IValue(std::int64_t{6}));
  std::stringstream stored;
  out.save_to(stored);
  torch::serialize::InputArchive in;
  in.load_from(stored);

  torch::nn::Sequential target = filledNetwork(0.0f);
  BestEpoch resumed;
  ASSERT_TRUE(resumed.load(in, "best_epoch", *target));
  EXPECT_EQ(resumed.epoch(), 5);
  EXPECT_EQ(resumed.iou(), 0.7);
  resumed.copyTo(*target);
  EXPECT_TRUE(holds(*target, 3.0f));
  // A resumed run goes on comparing with the score it left off with.
  EXPECT_FALSE(resumed.offer(*filledNetwork(4.0f), 6, 0.65));

  // A checkpoint of an older dynalabel, or of a run that kept none, has none.
  EXPECT_FALSE(resumed.load(in, "another_key", *target));
  EXPECT_EQ(resumed.epoch(), 0);
  BestEpoch none;
  torch::serialize::OutputArchive empty_out;
  none.save(empty_out, "best_epoch");
  std::stringstream empty;
  empty_out.save_to(empty);
  torch::serialize::InputArchive empty_in;
  empty_in.load_from(empty);
  EXPECT_TRUE(resumed.load(empty_in, "best_epoch", *target));
  EXPECT_EQ(resumed.epoch(), 0);

  // Weights of another network are refused.
  torch::nn::Sequential wider(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 3, 1)));
  torch::serialize::InputArchive again;
  stored.seekg(0);
  again.load_from(stored);
  EXPECT_THROW(resumed.load(again, "best_epoch", *wider), std::invalid_argument);
}

}  // namespace
}  // namespace dynalabel::learning
