#include "core/learning/knn_vote.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace dynalabel::learning {

float knnVote(const RangeImage& pixels, const float* probability, int ring, int column, float range,
              const PredictorOptions& options, float threshold, int static_up_to) {
  const auto at = [&](int row, int col) {
    return probability[static_cast<std::size_t>(row) * static_cast<std::size_t>(pixels.cols()) +
                       static_cast<std::size_t>(col)];
  };
  // |range difference| and probability of each candidate; a fixed array, no allocation per point.
  std::array<std::pair<float, float>, kMaxKnnWindow * kMaxKnnWindow> near;
  std::size_t found = 0;
  const int half = std::min(options.knn_window, kMaxKnnWindow) / 2;
  std::array<int, kMaxKnnWindow> cols;  // wrapped around the sweep once, not per row
  for (int dc = -half; dc <= half; ++dc)
    cols[static_cast<std::size_t>(dc + half)] = pixels.wrapColumn(column + dc);
  for (int row = std::max(ring - half, 0); row <= std::min(ring + half, pixels.rows() - 1); ++row) {
    for (int c = 0; c <= 2 * half; ++c) {
      const int col = cols[static_cast<std::size_t>(c)];
      if (pixels.empty(row, col)) continue;
      const float d = std::abs(pixels.range(row, col) - range);
      if (d < options.knn_cutoff_m) near[found++] = {d, at(row, col)};
    }
  }
  const std::size_t k = std::min<std::size_t>(found, static_cast<std::size_t>(options.knn_k));
  if (k == 0) return at(ring, column);
  // The k nearest in any order: their votes and mean are all that is asked of them.
  if (k < found)
    std::nth_element(near.begin(), near.begin() + static_cast<long>(k) - 1,
                     near.begin() + static_cast<long>(found));
  int votes = 0;
  float sum = 0.0f;
  for (std::size_t j = 0; j < k; ++j) {
    votes += near[j].second > threshold ? 1 : 0;
    sum += near[j].second;
  }
  const float mean = sum / static_cast<float>(k);
  return 2 * votes > static_cast<int>(k)
             ? std::max(mean, static_cast<float>(static_up_to + 1) / 255.0f)
             : std::min(mean, static_cast<float>(static_up_to) / 255.0f);
}

}  // namespace dynalabel::learning
