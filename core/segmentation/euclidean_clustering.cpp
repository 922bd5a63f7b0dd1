#include "core/segmentation/euclidean_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace dynalabel::segmentation {
namespace {

struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int32_t find(std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

std::uint64_t cellKey(int x, int y, int z) {
  constexpr std::uint64_t m = (1u << 21) - 1;
  return ((static_cast<std::uint64_t>(x) & m) << 42) | ((static_cast<std::uint64_t>(y) & m) << 21) |
         (static_cast<std::uint64_t>(z) & m);
}

}  // namespace

std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<std::int32_t>& members,
                                            float radius) {
  const std::size_t n = members.size();
  std::vector<std::int32_t> cluster(n, -1);
  if (n == 0) return cluster;
  // Grid with cells of the radius: neighbours are in the 27 surrounding cells.
  const float inv = 1.0f / radius;
  std::vector<Eigen::Vector3i> cell(n);
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> grid;
  grid.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f q = points[static_cast<std::size_t>(members[k])] * inv;
    cell[k] =
        Eigen::Vector3i(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                        static_cast<int>(std::floor(q.z())));
    grid[cellKey(cell[k].x(), cell[k].y(), cell[k].z())].push_back(static_cast<std::int32_t>(k));
  }
  UnionFind uf(n);
  const float r2 = radius * radius;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(members[k])];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(cellKey(cell[k].x() + dx, cell[k].y() + dy, cell[k].z() + dz));
          if (it == grid.end()) continue;
          for (std::int32_t j : it->second) {
            if (static_cast<std::size_t>(j) <= k) continue;
            if ((points[static_cast<std::size_t>(members[static_cast<std::size_t>(j)])] - p)
                    .squaredNorm() <= r2)
              uf.unite(static_cast<std::int32_t>(k), j);
          }
        }
  }
  std::vector<std::int32_t> id_of_root(n, -1);
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t root = uf.find(static_cast<std::int32_t>(k));
    if (id_of_root[static_cast<std::size_t>(root)] < 0)
      id_of_root[static_cast<std::size_t>(root)] = next++;
    cluster[k] = id_of_root[static_cast<std::size_t>(root)];
  }
  return cluster;
}

float clusterDiameter(const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::int32_t>& members) {
  if (members.size() < 2) return 0.0f;
  if (members.size() > 256) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (auto i : members) {
      lo = lo.cwiseMin(points[static_cast<std::size_t>(i)]);
      hi = hi.cwiseMax(points[static_cast<std::size_t>(i)]);
    }
    return (hi - lo).norm();
  }
  float best = 0.0f;
  for (std::size_t a = 0; a < members.size(); ++a)
    for (std::size_t b = a + 1; b < members.size(); ++b)
      best = std::max(best, (points[static_cast<std::size_t>(members[a])] -
                             points[static_cast<std::size_t>(members[b])])
                                .squaredNorm());
  return std::sqrt(best);
}

}  // namespace dynalabel::segmentation
