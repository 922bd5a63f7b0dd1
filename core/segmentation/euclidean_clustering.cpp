#include "core/segmentation/euclidean_clustering.hpp"

#include "core/geometry/voxel_key.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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

}  // namespace

std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<std::int32_t>& members,
                                            float radius) {
  const std::size_t n = members.size();
  std::vector<std::int32_t> cluster(n, -1);
  if (n == 0) return cluster;
  // Cells whose diagonal is the radius: the points of one cell are all neighbours, so cells,
  // not points, are joined, each pair of cells at the first pair of points close enough.
  const float inverse = std::sqrt(3.0f) / radius;
  struct Member {
    std::uint64_t key;
    std::int32_t k;
  };
  std::vector<Member> sorted(n);
  std::vector<Eigen::Vector3i> cell_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_of[k] = voxelOf(points[static_cast<std::size_t>(members[k])], inverse);
    sorted[k] = {voxelKey(cell_of[k]), static_cast<std::int32_t>(k)};
  }
  std::sort(sorted.begin(), sorted.end(), [](const Member& a, const Member& b) {
    return a.key != b.key ? a.key < b.key : a.k < b.k;
  });
  struct Cell {
    std::uint64_t key;
    std::size_t begin, end;
  };
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && sorted[j].key == sorted[i].key) ++j;
    cells.push_back({sorted[i].key, i, j});
    i = j;
  }
  UnionFind uf(cells.size());
  const float r2 = radius * radius;
  const auto position = [&](std::size_t s) {
    return points[static_cast<std::size_t>(members[static_cast<std::size_t>(sorted[s].k)])];
  };
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Eigen::Vector3i base = cell_of[static_cast<std::size_t>(sorted[cells[c].begin].k)];
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -2; dz <= 2; ++dz) {
          const std::uint64_t key = voxelKey(base.x() + dx, base.y() + dy, base.z() + dz);
          const auto it =
              std::lower_bound(cells.begin(), cells.end(), key,
                               [](const Cell& x, std::uint64_t k) { return x.key < k; });
          if (it == cells.end() || it->key != key) continue;
          const auto d = static_cast<std::size_t>(it - cells.begin());
          if (d <= c ||
              uf.find(static_cast<std::int32_t>(c)) == uf.find(static_cast<std::int32_t>(d)))
            continue;
          bool close = false;
          for (std::size_t a = cells[c].begin; a < cells[c].end && !close; ++a)
            for (std::size_t b = it->begin; b < it->end && !close; ++b)
              close = (position(a) - position(b)).squaredNorm() <= r2;
          if (close) uf.unite(static_cast<std::int32_t>(c), static_cast<std::int32_t>(d));
        }
  }
  // Cluster ids in the order members first appear.
  std::vector<std::int32_t> id_of_root(cells.size(), -1), cell_id(n);
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t s = cells[c].begin; s < cells[c].end; ++s)
      cell_id[static_cast<std::size_t>(sorted[s].k)] = static_cast<std::int32_t>(c);
  std::int32_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t root = uf.find(cell_id[k]);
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
