// Validation during a training: the confusions it counts at many thresholds, plain and averaged
// with the mirror image, agree with the probabilities inference labels by, and the threshold it
// chooses is the best of a grid wide enough for any loss.
#include <gtest/gtest.h>

#include "core/learning/knn_vote.hpp"
#include "core/learning/moving_probability.hpp"
#include "core/learning/predictor_options.hpp"
#include "core/learning/validation.hpp"

namespace dynalabel::learning {
namespace {

using evaluation::Confusion;

/// A 16 x 64 scan of random inputs whose every pixel is scored, a random third of them moving.
Sample randomSample(int seed) {
  torch::manual_seed(seed);
  Sample s;
  s.image = torch::randn({kScanChannels, 16, 64}).to(torch::kHalf);
  s.mask = torch::ones({1, 16, 64}).to(torch::kHalf);
  const torch::Tensor moving = torch::rand({16 * 64}) < 1.0 / 3.0;
  for (std::int32_t k = 0; k < 16 * 64; ++k) {
    s.scored_pixels.push_back(k);
    s.scored_moving.push_back(moving[k].item<bool>() ? 1 : 0);
  }
  return s;
}

/// The confusion of labelling the sample's scored pixels moving above `threshold` of `probability`
/// as inference stores it.
void addCounts(const Sample& s, const torch::Tensor& probability, float threshold, Confusion& c) {
  const torch::Tensor flat = probability.flatten();
  for (std::size_t k = 0; k < s.scored_pixels.size(); ++k) {
    const int value = storedProbability(flat[s.scored_pixels[k]].item<float>());
    c.add(value > staticUpTo(threshold), s.scored_moving[k] != 0);
  }
}

void expectSame(const Confusion& a, const Confusion& b, const std::string& what) {
  EXPECT_EQ(a.tp, b.tp) << what;
  EXPECT_EQ(a.fp, b.fp) << what;
  EXPECT_EQ(a.fn, b.fn) << what;
  EXPECT_EQ(a.tn, b.tn) << what;
}

TEST(Validation, CountsWhatInferenceWouldLabelPlainAndAveragedWithTheMirrorImage) {
  MiniNet3D net(Variant::Tiny, kScanChannels);
  const std::vector<Sample> samples = {randomSample(1), randomSample(2)};
  const std::array<float, 2> weights = {1.0f, 3.0f};
  const Normalization norm = Normalization::identity(kScanChannels);
  // An untrained network's probabilities lie close together: thresholds at their quartiles
  // divide the scans, the others take all or none.
  const torch::Tensor quartiles = [&] {
    torch::NoGradGuard no_grad;
    net->eval();
    const Sample& s = samples[0];
    return movingProbability(net, s.floatImage(), s.floatMask(), weights, nullptr)
        .flatten()
        .quantile(torch::tensor({0.25f, 0.5f, 0.75f}));
  }();
  const std::vector<float> thresholds = {0.05f, quartiles[0].item<float>(),
                                         quartiles[1].item<float>(), quartiles[2].item<float>(),
                                         0.95f};
  const ThresholdConfusions got = validate(net, samples, weights, thresholds, &norm);
  ASSERT_EQ(got.plain.size(), thresholds.size());
  ASSERT_EQ(got.mirror_averaged.size(), thresholds.size());
  EXPECT_TRUE(validate(net, samples, weights, thresholds).mirror_averaged.empty());

  torch::NoGradGuard no_grad;
  net->eval();
  for (std::size_t t = 0; t < thresholds.size(); ++t) {
    Confusion plain, mirrored;
    for (const Sample& s : samples) {
      const torch::Tensor image = s.floatImage(), mask = s.floatMask();
      addCounts(s, movingProbability(net, image, mask, weights, nullptr), thresholds[t], plain);
      addCounts(s, movingProbability(net, image, mask, weights, &norm), thresholds[t], mirrored);
    }
    expectSame(got.plain[t], plain, "plain at " + std::to_string(thresholds[t]));
    expectSame(got.mirror_averaged[t], mirrored, "mirror at " + std::to_string(thresholds[t]));
    EXPECT_EQ(plain.tp + plain.fp + plain.fn + plain.tn, 2u * 16 * 64);
  }
  // The mirror image is another forward pass: the averaged labels are not the plain ones.
  bool differ = false;
  for (std::size_t t = 0; t < thresholds.size(); ++t)
    differ = differ || got.plain[t].tp + got.plain[t].fp !=
                           got.mirror_averaged[t].tp + got.mirror_averaged[t].fp;
  EXPECT_TRUE(differ);
}

TEST(Validation, EachSetIsCountedAsIfItWereValidatedAlone) {
  MiniNet3D net(Variant::Tiny, kScanChannels);
  // Sets 0 and 2 have scans; set 1 has none (its scans were unlabelled).
  std::vector<Sample> samples = {randomSample(5), randomSample(6), randomSample(7)};
  samples[0].set = 2;
  samples[2].set = 2;
  const std::array<float, 2> weights = {1.0f, 3.0f};
  const std::vector<float> thresholds = {0.3f, 0.5f, 0.7f};
  const ThresholdConfusions got = validate(net, samples, weights, thresholds);
  ASSERT_EQ(got.plain_by_set.size(), 3u);
  const ThresholdConfusions first = validate(net, {samples[1]}, weights, thresholds);
  const ThresholdConfusions third = validate(net, {samples[0], samples[2]}, weights, thresholds);
  for (std::size_t t = 0; t < thresholds.size(); ++t) {
    const std::string at = " at " + std::to_string(thresholds[t]);
    expectSame(got.plain_by_set[0][t], first.plain[t], "set 0" + at);
    expectSame(got.plain_by_set[1][t], Confusion{}, "set 1" + at);
    expectSame(got.plain_by_set[2][t], third.plain[t], "set 2" + at);
    Confusion pooled = first.plain[t];
    pooled += third.plain[t];
    expectSame(got.plain[t], pooled, "the sets pooled" + at);
  }
  // Scores by set: the set without scans and a fourth one no sample is of score nothing, not
  // the perfect score of an empty confusion.
  const std::vector<ValidationScore> scores = scoresBySet(got, 1, 4);
  ASSERT_EQ(scores.size(), 4u);
  EXPECT_DOUBLE_EQ(scores[0].iou, first.plain[1].iou());
  EXPECT_DOUBLE_EQ(scores[2].recall, third.plain[1].recall());
  EXPECT_EQ(scores[1].iou, 0.0);
  EXPECT_EQ(scores[3].iou, 0.0);
}

TEST(Validation, WithTheirVotersItCountsTheLabelsOfTheKnnVoteAtEachThreshold) {
  MiniNet3D net(Variant::Tiny, kScanChannels);
  Sample voted = randomSample(3);
  // Each pixel's voters: itself and its row's neighbours left and right; the first pixel has
  // none and keeps its own probability.
  for (std::int32_t k = 0; k < 16 * 64; ++k) {
    const std::int32_t row = k / 64, col = k % 64;
    const std::vector<std::int32_t> mine =
        k == 0
            ? std::vector<std::int32_t>{}
            : std::vector<std::int32_t>{k, row * 64 + (col + 63) % 64, row * 64 + (col + 1) % 64};
    voted.addVoters(mine.data(), static_cast<int>(mine.size()));
  }
  const std::array<float, 2> weights = {1.0f, 3.0f};
  const torch::Tensor probability = [&] {
    torch::NoGradGuard no_grad;
    net->eval();
    return movingProbability(net, voted.floatImage(), voted.floatMask(), weights, nullptr)
        .flatten()
        .contiguous();
  }();
  const torch::Tensor quartiles = probability.quantile(torch::tensor({0.25f, 0.5f, 0.75f}));
  const std::vector<float> thresholds = {quartiles[0].item<float>(), quartiles[1].item<float>(),
                                         quartiles[2].item<float>()};
  const ThresholdConfusions got = validate(net, {voted}, weights, thresholds);
  Sample unvoted = voted;
  unvoted.scored_voters.clear();
  unvoted.scored_voters_from.clear();
  const ThresholdConfusions plain = validate(net, {unvoted}, weights, thresholds);
  const float* p = probability.data_ptr<float>();
  bool differ = false;
  for (std::size_t t = 0; t < thresholds.size(); ++t) {
    Confusion expected;
    for (std::size_t k = 0; k < voted.scored_pixels.size(); ++k) {
      const std::int32_t* voters = voted.scored_voters.data() + (k == 0 ? 0 : 3 * (k - 1));
      const float moving = knnVote(p, voters, k == 0 ? 0 : 3, p[voted.scored_pixels[k]],
                                   thresholds[t], staticUpTo(thresholds[t]));
      expected.add(storedProbability(moving) > staticUpTo(thresholds[t]),
                   voted.scored_moving[k] != 0);
    }
    expectSame(got.plain[t], expected, "voted at " + std::to_string(thresholds[t]));
    differ = differ || got.plain[t].tp + got.plain[t].fp != plain.plain[t].tp + plain.plain[t].fp;
  }
  // The vote smooths the labels along each row: they are not the pixels' own.
  EXPECT_TRUE(differ);
}

TEST(Validation, ASampleWhoseVotersDoNotMatchItsScoredPointsIsRefused) {
  MiniNet3D net(Variant::Tiny, kScanChannels);
  Sample s = randomSample(4);
  const std::int32_t own = 7;
  s.addVoters(&own, 1);  // voters for one point of 1,024
  EXPECT_THROW(validate(net, {s}, {1.0f, 3.0f}, {0.5f}), std::invalid_argument);
}

TEST(Validation, TheGridRunsFromNearlyNothingToNearlyAllInTwentieths) {
  const std::vector<float> grid = thresholdGrid();
  ASSERT_EQ(grid.size(), 19u);
  EXPECT_FLOAT_EQ(grid.front(), 0.05f);
  EXPECT_FLOAT_EQ(grid.back(), 0.95f);
  for (std::size_t k = 1; k < grid.size(); ++k) EXPECT_NEAR(grid[k] - grid[k - 1], 0.05f, 1e-6f);
}

/// A confusion of IoU `hits` / 10.
Confusion iouOfTenths(std::uint64_t hits) {
  Confusion c;
  c.tp = hits;
  c.fp = 10 - hits;
  c.tn = 100;
  return c;
}

TEST(Validation, TheBestThresholdIsTheOneOfHighestIoUEvenAtTheGridsEnd) {
  const std::vector<float> grid = {0.05f, 0.1f, 0.5f, 0.9f};
  const auto [low, low_score] =
      bestThreshold(grid, {iouOfTenths(8), iouOfTenths(6), iouOfTenths(5), iouOfTenths(1)}, 0.5f);
  EXPECT_EQ(low, 0.05f);
  EXPECT_NEAR(low_score.iou, 0.8, 1e-9);
  EXPECT_NEAR(low_score.precision, 0.8, 1e-9);
  const auto [high, high_score] =
      bestThreshold(grid, {iouOfTenths(1), iouOfTenths(2), iouOfTenths(3), iouOfTenths(4)}, 0.05f);
  EXPECT_EQ(high, 0.9f);
  EXPECT_NEAR(high_score.iou, 0.4, 1e-9);
}

TEST(Validation, OfEqualScoresTheThresholdNearestTheUsualOneIsChosen) {
  const std::vector<float> grid = {0.2f, 0.4f, 0.6f, 0.8f};
  const std::vector<Confusion> level = {iouOfTenths(7), iouOfTenths(7), iouOfTenths(7),
                                        iouOfTenths(3)};
  EXPECT_EQ(bestThreshold(grid, level, 0.55f).first, 0.6f);
  EXPECT_EQ(bestThreshold(grid, level, 0.1f).first, 0.2f);
  EXPECT_THROW(bestThreshold(grid, {iouOfTenths(7)}, 0.5f), std::invalid_argument);
  EXPECT_THROW(bestThreshold({}, {}, 0.5f), std::invalid_argument);
}

}  // namespace
}  // namespace dynalabel::learning
