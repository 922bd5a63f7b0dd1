#include "core/learning/knn_vote.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace dynalabel::learning {

int knnVoters(const RangeImage& pixels, int ring, int column, float range,
              const PredictorOptions& options, std::int32_t* voters) {
  // |range difference| and pixel of each candidate; a fixed array, no allocation per point.
  std::array<std::pair<float, std::int32_t>, kMaxKnnVoters> near;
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
      if (d < options.knn_cutoff_m) near[found++] = {d, row * pixels.cols() + col};
    }
  }
  const std::size_t k = std::min<std::size_t>(found, static_cast<std::size_t>(options.knn_k));
  // The k nearest in any order: their votes and mean are all that is asked of them.
  if (k > 0 && k < found)
    std::nth_element(near.begin(), near.begin() + static_cast<long>(k) - 1,
                     near.begin() + static_cast<long>(found));
  for (std::size_t j = 0; j < k; ++j) voters[j] = near[j].second;
  return static_cast<int>(k);
}

float knnVote(const float* probability, const std::int32_t* voters, int count, float own,
              float threshold, int static_up_to) {
  if (count <= 0) return own;
  int votes = 0;
  float sum = 0.0f;
  for (int j = 0; j < count; ++j) {
    const float p = probability[voters[j]];
    votes += p > threshold ? 1 : 0;
    sum += p;
  }
  const float mean = sum / static_cast<float>(count);
  return 2 * votes > count ? std::max(mean, static_cast<float>(static_up_to + 1) / 255.0f)
                           : std::min(mean, static_cast<float>(static_up_to) / 255.0f);
}

}  // namespace dynalabel::learning
