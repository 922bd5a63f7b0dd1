// The k-NN vote after the network: a point's label is that of its nearest points in range
// around its pixel, so lone false alarms go and a point hidden behind another takes its own
// surface's label, not the one its pixel shows.
#include <algorithm>
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "core/learning/knn_vote.hpp"

namespace dynalabel::learning {
namespace {

constexpr int kRows = 3, kCols = 8;
constexpr float kThreshold = 0.5f;

struct Image {
  RangeImage pixels{kRows, kCols};
  std::vector<float> probability = std::vector<float>(kRows * kCols, 0.0f);
  void set(int row, int col, float range, float p) {
    pixels.set(row, col, row * kCols + col, range);
    probability[static_cast<std::size_t>(row * kCols + col)] = p;
  }
  /// Every pixel at `range` with probability `p`.
  void fill(float range, float p) {
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kCols; ++c) set(r, c, range, p);
  }
  float vote(int row, int col, float range, float threshold = kThreshold) const {
    std::array<std::int32_t, kMaxKnnVoters> voters;
    const int count = knnVoters(pixels, row, col, range, PredictorOptions{}, voters.data());
    return knnVote(probability.data(), voters.data(), count,
                   probability[static_cast<std::size_t>(row * kCols + col)], threshold,
                   staticUpTo(threshold));
  }
};

TEST(KnnVote, ALoneFalseAlarmTakesItsNeighboursLabel) {
  Image image;
  image.fill(10.1f, 0.1f);
  image.set(1, 3, 10.0f, 0.9f);
  const float voted = image.vote(1, 3, 10.0f);
  EXPECT_LE(voted, staticUpTo(kThreshold) / 255.0f);
  // The mean of the five nearest: itself and four at 0.1.
  EXPECT_NEAR(voted, (0.9f + 4 * 0.1f) / 5.0f, 1e-6);
}

TEST(KnnVote, OnlyPointsWithinTheCutoffInRangeVote) {
  Image image;
  image.fill(20.0f, 0.1f);  // the wall behind
  image.set(1, 3, 10.0f, 0.9f);
  image.set(1, 4, 10.4f, 0.8f);
  image.set(0, 3, 10.2f, 0.7f);
  // Three points of the person within 1 m, all moving: the wall 10 m behind has no say.
  const float voted = image.vote(1, 3, 10.0f);
  EXPECT_GT(voted, staticUpTo(kThreshold) / 255.0f);
  EXPECT_NEAR(voted, (0.9f + 0.8f + 0.7f) / 3.0f, 1e-6);
}

TEST(KnnVote, APointHiddenBehindAnotherTakesItsOwnSurfacesLabel) {
  Image image;
  image.fill(20.0f, 0.1f);
  image.set(1, 3, 10.0f, 0.9f);  // a person shown in the pixel; the point is the wall behind
  EXPECT_LE(image.vote(1, 3, 20.0f), staticUpTo(kThreshold) / 255.0f);
  // Nothing near its range anywhere around: it keeps what its pixel shows.
  EXPECT_FLOAT_EQ(image.vote(1, 3, 35.0f), 0.9f);
}

TEST(KnnVote, TheWindowWrapsAroundTheSweepAndStopsAtTheTopAndBottomRows) {
  Image image;
  image.fill(10.0f, 0.9f);
  for (int r = 0; r < kRows; ++r)
    for (const int c : {0, 1, 2, kCols - 2, kCols - 1}) image.set(r, c, 10.0f, 0.9f);
  for (int r = 0; r < kRows; ++r)
    for (const int c : {3, 4, 5}) image.set(r, c, 10.0f, 0.1f);
  // Column 0 at the top row: its window reaches columns 6, 7, 1 and 2 (wrapped), all moving.
  EXPECT_GT(image.vote(0, 0, 10.0f), staticUpTo(kThreshold) / 255.0f);
}

TEST(KnnVote, TheVotersAreTheKNearestInRangeAndVoteAtAnyThreshold) {
  Image image;
  image.fill(30.0f, 0.1f);  // all beyond the cutoff
  // Around (1, 3): six points within 1 m; the five nearest in range vote.
  const std::vector<std::pair<int, int>> near = {{1, 3}, {1, 4}, {0, 3}, {2, 2}, {0, 4}, {2, 4}};
  const std::vector<float> ranges = {10.0f, 10.1f, 10.2f, 10.3f, 10.4f, 10.9f};
  const std::vector<float> probabilities = {0.6f, 0.6f, 0.4f, 0.4f, 0.6f, 0.0f};
  for (std::size_t j = 0; j < near.size(); ++j)
    image.set(near[j].first, near[j].second, ranges[j], probabilities[j]);
  std::array<std::int32_t, kMaxKnnVoters> voters;
  const int count = knnVoters(image.pixels, 1, 3, 10.0f, PredictorOptions{}, voters.data());
  ASSERT_EQ(count, 5);
  std::vector<std::int32_t> got(voters.begin(), voters.begin() + count);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::int32_t>{0 * kCols + 3, 0 * kCols + 4, 1 * kCols + 3,
                                            1 * kCols + 4, 2 * kCols + 2}));
  // The same voters, three of five above 0.5 but none above 0.7: the threshold decides.
  EXPECT_GT(image.vote(1, 3, 10.0f, 0.5f), staticUpTo(0.5f) / 255.0f);
  EXPECT_LE(image.vote(1, 3, 10.0f, 0.7f), staticUpTo(0.7f) / 255.0f);
  EXPECT_NEAR(image.vote(1, 3, 10.0f, 0.5f), (3 * 0.6f + 2 * 0.4f) / 5.0f, 1e-6);
}

}  // namespace
}  // namespace dynalabel::learning
