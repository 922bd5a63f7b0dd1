#include "core/segmentation/range_image_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace dynalabel::segmentation {
namespace {

/// Bogoslavskyi's beta for two points at ranges ra, rb seen psi radians apart.
float beta(float ra, float rb, float cos_psi) {
  const float d1 = std::max(ra, rb), d2 = std::min(ra, rb);
  const float sin_psi = std::sqrt(std::max(0.0f, 1.0f - cos_psi * cos_psi));
  return std::atan2(d2 * sin_psi, d1 - d2 * cos_psi);
}

}  // namespace

std::vector<std::int32_t> growClustersFromSeeds(
    const std::vector<Eigen::Vector3f>& sensor_points, const std::vector<float>& range,
    const RangeImage& image, const std::vector<std::uint8_t>& usable,
    const std::vector<std::uint8_t>& no_growth, const std::vector<std::int32_t>& seeds,
    float angle_threshold_deg, const std::vector<std::uint16_t>& ring,
    const std::vector<std::uint16_t>& column) {
  const std::size_t n = sensor_points.size();
  std::vector<std::int32_t> cluster(n, -1);
  const float threshold = angle_threshold_deg * 3.14159265f / 180.0f;
  auto cosAngle = [&](std::size_t a, std::size_t b) {
    return sensor_points[a].dot(sensor_points[b]) / (range[a] * range[b]);
  };
  std::deque<std::pair<int, int>> queue;
  std::int32_t next = 0;
  for (std::int32_t seed : seeds) {
    const auto s = static_cast<std::size_t>(seed);
    if (cluster[s] >= 0 || !usable[s]) continue;
    const int sr = ring[s], sc = column[s];
    if (sr >= image.rows() || sc >= image.cols()) continue;
    // Start from the point shown at the seed's pixel (the seed itself unless it collided).
    const std::int32_t start = image.index(sr, sc);
    if (start == RangeImage::kEmpty || cluster[static_cast<std::size_t>(start)] >= 0) continue;
    const std::int32_t id = next++;
    cluster[static_cast<std::size_t>(start)] = id;
    queue.emplace_back(sr, sc);
    while (!queue.empty()) {
      const auto [r, c] = queue.front();
      queue.pop_front();
      const auto p = static_cast<std::size_t>(image.index(r, c));
      if (no_growth[p] && p != static_cast<std::size_t>(start)) continue;
      const int nbs[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
      for (const auto& nb : nbs) {
        if (nb[0] < 0 || nb[0] >= image.rows()) continue;
        const int cc = image.wrapColumn(nb[1]);
        const std::int32_t j = image.index(nb[0], cc);
        if (j == RangeImage::kEmpty) continue;
        const auto q = static_cast<std::size_t>(j);
        if (cluster[q] >= 0 || !usable[q]) continue;
        if (beta(range[p], range[q], cosAngle(p, q)) <= threshold) continue;
        cluster[q] = id;
        queue.emplace_back(nb[0], cc);
      }
    }
  }
  // Points hidden behind a closer point of the same pixel follow that point when close to it.
  const float pixel_cos = std::cos(2.0f * 3.14159265f / static_cast<float>(image.cols()));
  for (std::size_t i = 0; i < n; ++i) {
    if (cluster[i] >= 0 || !usable[i] || ring[i] >= image.rows() || column[i] >= image.cols())
      continue;
    const std::int32_t owner = image.index(ring[i], column[i]);
    if (owner == RangeImage::kEmpty || static_cast<std::size_t>(owner) == i) continue;
    const auto o = static_cast<std::size_t>(owner);
    if (cluster[o] >= 0 && beta(range[o], range[i], pixel_cos) > threshold) cluster[i] = cluster[o];
  }
  return cluster;
}

}  // namespace dynalabel::segmentation
