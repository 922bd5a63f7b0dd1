#include "core/segmentation/ground_removal.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include <Eigen/Eigenvalues>

namespace dynalabel::segmentation {
namespace {

constexpr float kRadToDeg = 57.29577951308232f;

struct Plane {
  Eigen::Vector3f normal;  ///< unit, pointing up
  float d = 0.0f;          ///< normal . p + d = 0
  float distance(const Eigen::Vector3f& p) const { return std::abs(normal.dot(p) + d); }
  /// Height of the plane straight above or below (x, y).
  float heightAt(const Eigen::Vector2f& xy) const {
    return -(d + normal.head<2>().dot(xy)) / normal.z();
  }
};

/// Deterministic generator for RANSAC sampling.
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
};

std::optional<Plane> fitPlaneLeastSquares(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<std::int32_t>& members) {
  if (members.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : members) mean += points[static_cast<std::size_t>(i)].cast<double>();
  mean /= static_cast<double>(members.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (auto i : members) {
    const Eigen::Vector3d q = points[static_cast<std::size_t>(i)].cast<double>() - mean;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Eigen::Vector3d n = solver.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  Plane plane;
  plane.normal = n.cast<float>();
  plane.d = static_cast<float>(-n.dot(mean));
  return plane;
}

/// RANSAC over `candidates`; planes must be within the candidate angle of horizontal.
std::optional<Plane> ransacPlane(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<std::int32_t>& candidates,
                                 const GroundParams& params, std::uint64_t seed) {
  if (candidates.size() < 10) return std::nullopt;
  SplitMix rng{seed};
  // Score hypotheses on a subsample; thousands of points decide a plane as well as all of them.
  std::vector<std::int32_t> sample;
  const std::size_t stride = std::max<std::size_t>(1, candidates.size() / 2000);
  for (std::size_t k = 0; k < candidates.size(); k += stride) sample.push_back(candidates[k]);
  const float threshold = static_cast<float>(params.ransac_threshold_m);
  const float min_normal_z =
      std::cos(static_cast<float>(params.candidate_max_angle_deg) / kRadToDeg);
  std::optional<Plane> best;
  std::size_t best_count = 0;
  for (int it = 0; it < params.ransac_iterations; ++it) {
    const Eigen::Vector3f& a = points[static_cast<std::size_t>(sample[rng.next() % sample.size()])];
    const Eigen::Vector3f& b = points[static_cast<std::size_t>(sample[rng.next() % sample.size()])];
    const Eigen::Vector3f& c = points[static_cast<std::size_t>(sample[rng.next() % sample.size()])];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float norm = n.norm();
    if (norm < 1e-6f) continue;
    n /= norm;
    if (n.z() < 0) n = -n;
    if (n.z() < min_normal_z) continue;
    const Plane h{n, -n.dot(a)};
    std::size_t count = 0;
    for (auto i : sample)
      count += h.distance(points[static_cast<std::size_t>(i)]) < threshold ? 1 : 0;
    if (count > best_count) {
      best_count = count;
      best = h;
    }
  }
  if (!best || best_count < 3 || best_count * 10 < sample.size()) return std::nullopt;
  // Refine on the inliers, keep the refinement only if it is still near horizontal.
  std::vector<std::int32_t> inliers;
  for (auto i : sample)
    if (best->distance(points[static_cast<std::size_t>(i)]) < threshold) inliers.push_back(i);
  if (auto refined = fitPlaneLeastSquares(points, inliers);
      refined && refined->normal.z() >= min_normal_z)
    best = refined;
  return best;
}

}  // namespace

std::vector<float> elevationAngles(const std::vector<Eigen::Vector3f>& points,
                                   const RangeImage& image, const Eigen::Vector3f& origin) {
  std::vector<float> angle(points.size(), 90.0f);
  for (int c = 0; c < image.cols(); ++c) {
    for (int r = 0; r < image.rows(); ++r) {
      const std::int32_t i = image.index(r, c);
      if (i == RangeImage::kEmpty) continue;
      // Nearest valid pixel below (two rows at most), else above for the bottom of a column.
      int row = -1;
      for (int k = 1; k <= 2 && row < 0; ++k)
        if (r + k < image.rows() && !image.empty(r + k, c)) row = r + k;
      for (int k = 1; k <= 2 && row < 0; ++k)
        if (r - k >= 0 && !image.empty(r - k, c)) row = r - k;
      if (row < 0) continue;
      // On a horizontal surface (ground or ceiling) the beam that is steeper lands nearer; when
      // it lands farther, the pair straddles a depth jump (an object's edge against the ground
      // behind) and gives no angle.
      const auto j = static_cast<std::size_t>(image.index(row, c));
      const float ri = image.range(r, c), rj = image.range(row, c);
      const float steep_i = std::abs(points[static_cast<std::size_t>(i)].z() - origin.z()) / ri;
      const float steep_j = std::abs(points[j].z() - origin.z()) / rj;
      if ((steep_i - steep_j) * (ri - rj) > 0.0f) continue;
      const Eigen::Vector3f d = points[static_cast<std::size_t>(i)] - points[j];
      angle[static_cast<std::size_t>(i)] =
          std::atan2(std::abs(d.z()), d.head<2>().norm()) * kRadToDeg;
    }
  }
  return angle;
}

std::vector<Surface> detectGroundAndCeiling(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<std::uint8_t>& use,
                                            const RangeImage& image, const Eigen::Vector3f& origin,
                                            const GroundParams& params) {
  std::vector<Surface> surface(points.size(), Surface::None);
  const std::vector<float> angle = elevationAngles(points, image, origin);
  const float candidate_angle = static_cast<float>(params.candidate_max_angle_deg);
  std::vector<std::int32_t> below, above;
  for (int r = 0; r < image.rows(); ++r)
    for (int c = 0; c < image.cols(); ++c) {
      const std::int32_t i = image.index(r, c);
      if (i == RangeImage::kEmpty || !use[static_cast<std::size_t>(i)]) continue;
      if (angle[static_cast<std::size_t>(i)] >= candidate_angle) continue;
      (points[static_cast<std::size_t>(i)].z() < origin.z() ? below : above).push_back(i);
    }

  const float threshold = static_cast<float>(params.ransac_threshold_m);
  const float slope = std::tan(static_cast<float>(params.max_slope_deg) / kRadToDeg);
  const float max_slope_deg = static_cast<float>(params.max_slope_deg);
  // Height steps between neighbours may exceed the slope by the range noise (a few cm).
  constexpr float kStepTolerance = 0.05f;
  constexpr float kMaxRingGap = 1.0f;
  std::vector<std::uint8_t> visited(points.size(), 0);
  std::deque<std::pair<int, int>> queue;

  const std::pair<Surface, const std::vector<std::int32_t>*> kinds[2] = {
      {Surface::Ground, &below}, {Surface::Ceiling, &above}};
  std::optional<Plane> ground;
  for (const auto& [kind, candidates] : kinds) {
    const auto plane = ransacPlane(points, *candidates, params,
                                   params.seed * 2 + (kind == Surface::Ground ? 0 : 1));
    if (!plane) continue;
    if (kind == Surface::Ground) ground = plane;
    // Without a ground to measure from, any overhead plane may be a ceiling.
    if (kind == Surface::Ceiling && ground &&
        plane->heightAt(origin.head<2>()) - ground->heightAt(origin.head<2>()) <
            static_cast<float>(params.ceiling_min_height_m))
      continue;
    // Inliers among the low-angle candidates seed the growth.
    std::vector<std::pair<int, int>> seeds;
    std::vector<std::uint8_t> column_seen(static_cast<std::size_t>(image.cols()), 0);
    int columns = 0;
    for (int r = 0; r < image.rows(); ++r)
      for (int c = 0; c < image.cols(); ++c) {
        const std::int32_t i = image.index(r, c);
        if (i == RangeImage::kEmpty || !use[static_cast<std::size_t>(i)] ||
            surface[static_cast<std::size_t>(i)] != Surface::None)
          continue;
        const auto k = static_cast<std::size_t>(i);
        if (angle[k] < candidate_angle &&
            (points[k].z() < origin.z()) == (kind == Surface::Ground) &&
            plane->distance(points[k]) < threshold) {
          seeds.emplace_back(r, c);
          columns += column_seen[static_cast<std::size_t>(c)] ? 0 : 1;
          column_seen[static_cast<std::size_t>(c)] = 1;
        }
      }
    // A ceiling spans the view above the sensor; the flat underside of one object lifted
    // overhead covers only its few degrees of azimuth.
    if (kind == Surface::Ceiling &&
        columns < params.ceiling_min_azimuth_deg / 360.0 * static_cast<double>(image.cols()))
      continue;
    for (const auto& [r, c] : seeds) {
      const auto k = static_cast<std::size_t>(image.index(r, c));
      surface[k] = kind;
      visited[k] = 1;
      queue.emplace_back(r, c);
    }
    // Region growing over the range image along walkable slopes.
    while (!queue.empty()) {
      const auto [r, c] = queue.front();
      queue.pop_front();
      const auto p = static_cast<std::size_t>(image.index(r, c));
      const int nbs[4][2] = {{r - 1, c}, {r + 1, c}, {r, c - 1}, {r, c + 1}};
      for (const auto& nb : nbs) {
        if (nb[0] < 0 || nb[0] >= image.rows()) continue;
        const int cc = image.wrapColumn(nb[1]);
        const std::int32_t j = image.index(nb[0], cc);
        if (j == RangeImage::kEmpty) continue;
        const auto q = static_cast<std::size_t>(j);
        if (visited[q] || !use[q] || angle[q] >= max_slope_deg) continue;
        const Eigen::Vector3f d = points[q] - points[p];
        const float run = d.head<2>().norm();
        if (std::abs(d.z()) > slope * run + kStepTolerance) continue;
        // Neighbours in one ring on one surface are centimetres apart even at 100 m; a gap of a
        // metre is a depth jump to another surface (a box top seen against the ground behind).
        if (nb[0] == r && run > kMaxRingGap) continue;
        // The platform stands on the ground the plane fits, and a walkable slope leaves it by at
        // most the slope over the distance from the sensor. Between rings a depth jump can pass
        // the slope test (a person's head a metre away below ground 20 m off): not this one.
        if (kind == Surface::Ground && params.growth_keeps_to_plane &&
            plane->distance(points[q]) > threshold + slope * (points[q] - origin).head<2>().norm())
          continue;
        visited[q] = 1;
        surface[q] = kind;
        queue.emplace_back(nb[0], cc);
      }
    }
  }
  return surface;
}

}  // namespace dynalabel::segmentation
