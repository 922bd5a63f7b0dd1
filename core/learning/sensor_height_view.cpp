#include "core/learning/sensor_height_view.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace dynalabel::learning {
namespace {

constexpr int kX = 0, kY = 1, kZ = 2, kRange = 4;

float raw(const torch::TensorAccessor<float, 3>& image, int channel, int row, int col,
          const Normalization& n) {
  return image[channel][row][col] * n.std[channel] + n.mean[channel];
}

/// Fills the rows without points (NaN) linearly between those with some, and beyond the first
/// and last by their neighbours' spacing.
void interpolateMissingRows(std::vector<float>& elevation) {
  std::vector<int> known;
  for (int r = 0; r < static_cast<int>(elevation.size()); ++r)
    if (!std::isnan(elevation[r])) known.push_back(r);
  const auto line = [&](int a, int b, int r) {
    return elevation[a] +
           (elevation[b] - elevation[a]) * static_cast<float>(r - a) / static_cast<float>(b - a);
  };
  for (int r = 0; r < static_cast<int>(elevation.size()); ++r) {
    if (!std::isnan(elevation[r])) continue;
    const auto above = std::upper_bound(known.begin(), known.end(), r);
    if (above == known.begin())
      elevation[r] = line(known[0], known[1], r);
    else if (above == known.end())
      elevation[r] = line(known[known.size() - 2], known.back(), r);
    else
      elevation[r] = line(*(above - 1), *above, r);
  }
}

}  // namespace

std::vector<float> rowElevations(const torch::Tensor& image, const torch::Tensor& mask,
                                 const Normalization& n) {
  const auto im = image.accessor<float, 3>();
  const auto shown = mask.accessor<float, 3>();
  const int rows = static_cast<int>(image.size(1)), cols = static_cast<int>(image.size(2));
  std::vector<float> elevation(rows, std::numeric_limits<float>::quiet_NaN());
  int rows_with_points = 0;
  std::vector<float> in_row;
  for (int r = 0; r < rows; ++r) {
    in_row.clear();
    for (int c = 0; c < cols; ++c) {
      if (shown[0][r][c] < 0.5f) continue;
      const float x = raw(im, kX, r, c, n), y = raw(im, kY, r, c, n), z = raw(im, kZ, r, c, n);
      in_row.push_back(std::atan2(z, std::hypot(x, y)));
    }
    if (in_row.empty()) continue;
    auto middle = in_row.begin() + static_cast<std::ptrdiff_t>(in_row.size() / 2);
    std::nth_element(in_row.begin(), middle, in_row.end());
    elevation[r] = *middle;
    ++rows_with_points;
  }
  if (rows_with_points < 2) return {};
  interpolateMissingRows(elevation);
  return elevation;
}

void viewFromHeight(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target, float dz_m,
                    const Normalization& n) {
  if (dz_m == 0.0f) return;
  const std::vector<float> elevation = rowElevations(image, mask, n);
  if (elevation.empty()) return;
  const int rows = static_cast<int>(image.size(1)), cols = static_cast<int>(image.size(2));
  // Rows run top to bottom (elevation falling) in every sensor's image; a crop whose medians do
  // not is left alone rather than scrambled.
  for (int r = 1; r < rows; ++r)
    if (!(elevation[r] < elevation[r - 1])) return;
  const auto im = image.accessor<float, 3>();
  const auto shown = mask.accessor<float, 3>();
  // Per pixel of the new view: the range, z and row of the nearest point that falls on it.
  std::vector<float> nearest(static_cast<std::size_t>(rows) * cols,
                             std::numeric_limits<float>::infinity());
  std::vector<float> new_z(nearest.size());
  std::vector<int> from_row(nearest.size(), -1);
  const float half_top = 0.5f * (elevation[0] - elevation[1]);
  const float half_bottom = 0.5f * (elevation[rows - 2] - elevation[rows - 1]);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (shown[0][r][c] < 0.5f) continue;
      const float x = raw(im, kX, r, c, n), y = raw(im, kY, r, c, n);
      const float z = raw(im, kZ, r, c, n) - dz_m;
      const float horizontal = std::hypot(x, y);
      const float e = std::atan2(z, horizontal);
      if (e > elevation[0] + half_top || e < elevation[rows - 1] - half_bottom) continue;
      // The first row below e, or the one above it, whichever is nearer.
      const auto below = std::lower_bound(elevation.begin(), elevation.end(), e, std::greater<>());
      int to = static_cast<int>(below - elevation.begin());
      if (to == rows || (to > 0 && elevation[to - 1] - e < e - elevation[to])) --to;
      const std::size_t at = static_cast<std::size_t>(to) * cols + c;
      const float range = std::hypot(horizontal, z);
      if (range >= nearest[at]) continue;
      nearest[at] = range;
      new_z[at] = z;
      from_row[at] = r;
    }
  torch::Tensor seen_image = torch::zeros_like(image), seen_mask = torch::zeros_like(mask);
  torch::Tensor seen_target = torch::full_like(target, kIgnore);
  auto out = seen_image.accessor<float, 3>();
  auto out_mask = seen_mask.accessor<float, 3>();
  auto out_target = seen_target.accessor<std::int64_t, 2>();
  const auto in_target = target.accessor<std::int64_t, 2>();
  const int channels = static_cast<int>(image.size(0));
  for (int to = 0; to < rows; ++to)
    for (int c = 0; c < cols; ++c) {
      const std::size_t at = static_cast<std::size_t>(to) * cols + c;
      const int from = from_row[at];  // the column stays: the azimuth does not change
      if (from < 0) continue;
      for (int ch = 0; ch < channels; ++ch) out[ch][to][c] = im[ch][from][c];
      out[kZ][to][c] = (new_z[at] - n.mean[kZ]) / n.std[kZ];
      out[kRange][to][c] = (nearest[at] - n.mean[kRange]) / n.std[kRange];
      out_mask[0][to][c] = 1.0f;
      out_target[to][c] = in_target[from][c];
    }
  image = seen_image;
  mask = seen_mask;
  target = seen_target;
}

}  // namespace dynalabel::learning
