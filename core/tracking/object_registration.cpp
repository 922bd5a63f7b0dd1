#include "core/tracking/object_registration.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/geometry/voxel_key.hpp"

namespace dynalabel::tracking {

namespace {

std::vector<Eigen::Vector3f> shifted(const std::vector<Eigen::Vector3f>& world,
                                     const std::vector<std::int32_t>& points,
                                     const Eigen::Vector3f& shift) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  for (const auto i : points) out.push_back(world[static_cast<std::size_t>(i)] + shift);
  return out;
}

}  // namespace

PointHash::PointHash(const std::vector<Eigen::Vector3f>& world,
                     const std::vector<std::int32_t>& points, const Eigen::Vector3f& shift,
                     float radius)
    : radius2_(radius * radius), index_(shifted(world, points, shift), radius) {
  lo_ = Eigen::Vector3f::Constant(1e30f);
  hi_ = Eigen::Vector3f::Constant(-1e30f);
  for (const auto& p : index_.positions()) {
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
  lo_.array() -= radius;
  hi_.array() += radius;
}

std::optional<Eigen::Vector3f> PointHash::nearest(const Eigen::Vector3f& q) const {
  // Most questions are about points nowhere near: the box answers them.
  if ((q.array() < lo_.array()).any() || (q.array() > hi_.array()).any()) return std::nullopt;
  float best = radius2_;
  std::optional<Eigen::Vector3f> found;
  const auto& positions = index_.positions();
  index_.forEachNear(q, [&](std::size_t k) {
    const float d2 = (positions[k] - q).squaredNorm();
    if (d2 <= best) {
      best = d2;
      found = positions[k];
    }
  });
  return found;
}

bool lexicographic(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

bool inBox(const Eigen::Vector3f& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

namespace {

/// The horizontal shift within `reach` of `around` that lays the most points of `from` within
/// `cell` of a point of `to` (a search over a grid of shifts; ties go to the nearer shift).
Eigen::Vector3f bestShift(const std::vector<Eigen::Vector3f>& from_world,
                          const std::vector<std::int32_t>& from,
                          const std::vector<Eigen::Vector3f>& to_world,
                          const std::vector<std::int32_t>& to, const Eigen::Vector3f& around,
                          float reach, float cell) {
  if (to.empty() || from.empty()) return around;
  // Occupancy of `to` on a dense local grid of `cell`, grown by one cell.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  for (const auto i : to) {
    lo = lo.cwiseMin(to_world[static_cast<std::size_t>(i)]);
    hi = hi.cwiseMax(to_world[static_cast<std::size_t>(i)]);
  }
  lo.array() -= 2.0f * cell;
  hi.array() += 2.0f * cell;
  const Eigen::Vector3i size = ((hi - lo) / cell).cast<int>() + Eigen::Vector3i::Ones();
  if (static_cast<double>(size.x()) * size.y() * size.z() > 8e6) return around;
  std::vector<std::uint8_t> grid(static_cast<std::size_t>(size.x()) * size.y() * size.z(), 0);
  const auto at = [&](const Eigen::Vector3i& c) {
    return (static_cast<std::size_t>(c.x()) * size.y() + c.y()) * size.z() + c.z();
  };
  for (const auto i : to) {
    const Eigen::Vector3i c = ((to_world[static_cast<std::size_t>(i)] - lo) / cell).cast<int>();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) grid[at(c + Eigen::Vector3i(dx, dy, dz))] = 1;
  }
  const std::vector<std::int32_t>& sample = from;
  const std::size_t stride = 1;
  const int steps = static_cast<int>(std::ceil(reach / cell));
  Eigen::Vector3f best = around;
  std::size_t best_hits = 0;
  float best_distance = 0.0f;
  for (int sx = -steps; sx <= steps; ++sx)
    for (int sy = -steps; sy <= steps; ++sy) {
      const Eigen::Vector3f s = around + Eigen::Vector3f(sx * cell, sy * cell, 0.0f);
      std::size_t hits = 0;
      for (std::size_t k = 0; k < sample.size(); k += stride) {
        const Eigen::Vector3f q = from_world[static_cast<std::size_t>(sample[k])] + s - lo;
        const Eigen::Vector3i c = (q / cell).cast<int>();
        if (!(q.array() >= 0.0f).all() || (c.array() >= size.array()).any()) continue;
        hits += grid[at(c)];
      }
      const float distance = static_cast<float>(sx * sx + sy * sy);
      if (hits > best_hits || (hits == best_hits && hits > 0 && distance < best_distance)) {
        best_hits = hits;
        best_distance = distance;
        best = s;
      }
    }
  return best;
}

/// Where the points `from` (in `from_world`) went among `to` (in `to_world`): a translation-only
/// ICP from `shift`, each point matched to its nearest within a radius shrinking over `radii`.
Eigen::Vector3f refineShift(const std::vector<Eigen::Vector3f>& from_world,
                            const std::vector<std::int32_t>& from,
                            const std::vector<Eigen::Vector3f>& to_world,
                            const std::vector<std::int32_t>& to, Eigen::Vector3f shift,
                            std::initializer_list<float> radii, std::size_t min_matches) {
  for (const float radius : radii) {
    const PointHash target(to_world, to, Eigen::Vector3f::Zero(), radius);
    for (int iteration = 0; iteration < 10; ++iteration) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      std::size_t matches = 0;
      for (const auto i : from) {
        const Eigen::Vector3f p = from_world[static_cast<std::size_t>(i)] + shift;
        if (const auto q = target.nearest(p)) {
          sum += *q - p;
          ++matches;
        }
      }
      if (matches < min_matches) return shift;
      const Eigen::Vector3f step = sum / static_cast<float>(matches);
      shift += step;
      if (step.norm() < 0.01f) break;
    }
  }
  return shift;
}

}  // namespace

/// Where `from` went among `to`: the best horizontal shift within `reach` of `predicted`,
/// refined by ICP with correspondences within two and one `near`.
Eigen::Vector3f registerShift(const std::vector<Eigen::Vector3f>& from_world,
                              const std::vector<std::int32_t>& from,
                              const std::vector<Eigen::Vector3f>& to_world,
                              const std::vector<std::int32_t>& to, const Eigen::Vector3f& predicted,
                              float reach, float near, std::size_t min_matches) {
  const std::vector<std::int32_t>& sample = from;
  const Eigen::Vector3f coarse =
      bestShift(from_world, sample, to_world, to, predicted, reach, near);
  return refineShift(from_world, sample, to_world, to, coarse, {2.0f * near, near},
                     std::min(min_matches, sample.size()));
}

std::vector<std::int32_t> sampleByPosition(const std::vector<Eigen::Vector3f>& world,
                                           const std::vector<std::int32_t>& points,
                                           std::size_t at_most) {
  if (points.size() <= at_most) return points;
  // In order of position, so the choice does not depend on the order of points in a file.
  std::vector<std::int32_t> sorted(points);
  std::sort(sorted.begin(), sorted.end(), [&](std::int32_t a, std::int32_t b) {
    return lexicographic(world[static_cast<std::size_t>(a)], world[static_cast<std::size_t>(b)]);
  });
  std::vector<std::int32_t> out;
  out.reserve(at_most);
  for (std::size_t k = 0; k < at_most; ++k) out.push_back(sorted[k * sorted.size() / at_most]);
  return out;
}

}  // namespace dynalabel::tracking
