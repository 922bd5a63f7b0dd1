#include "core/odometry/loam_features.hpp"

#include "core/geometry/voxel_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

namespace dynalabel::odometry {
namespace {

// LOAM's geometric tests (reference implementation): a gap between neighbours wider than
// sqrt(0.1) m is a depth discontinuity; the farther side is occluded when, scaled to the same
// depth, the two points are within 10 % of the depth of each other.
constexpr float kDepthJumpSquared = 0.1f;
constexpr float kOcclusionRatio = 0.1f;
// A neighbour farther than 0.0002 * depth^2 (squared) on both sides: the beam grazes the surface.
constexpr float kGrazingFactor = 0.0002f;
// Suppression of neighbours around a picked feature stops at gaps larger than sqrt(0.05) m.
constexpr float kSuppressionGapSquared = 0.05f;

enum class Kind : std::int8_t { Flat = -1, None = 0, LessSharp = 1, Sharp = 2 };

struct Ring {
  std::vector<std::uint32_t> index;  ///< point indices in column order
  std::vector<Eigen::Vector3f> pos;
  std::vector<int> segment;
  std::vector<double> curvature;
  std::vector<std::uint8_t> picked;
  std::vector<Kind> kind;
  std::vector<int> dynamic_prefix;  ///< dynamic points among index[0..i)
};

class RingExtractor {
 public:
  RingExtractor(const Scan& scan, const FeatureConfig& config,
                const std::vector<std::uint8_t>* dynamic, ScanFeatures& out)
      : scan_(scan), config_(config), dynamic_(dynamic), out_(out), K_(config.kernel_half_width) {}

  void run(Ring& ring, std::vector<std::uint32_t>& less_flat) {
    const int n = static_cast<int>(ring.index.size());
    if (n < 2 * K_ + 1) return;
    prepare(ring);
    excludeUnreliable(ring);
    std::vector<int> order;
    const int sectors = config_.sectors_per_ring;
    for (int s = 0; s < sectors; ++s) {
      const int begin = K_ + (n - 2 * K_) * s / sectors;
      const int end = K_ + (n - 2 * K_) * (s + 1) / sectors;
      if (end <= begin) continue;
      order.resize(static_cast<std::size_t>(end - begin));
      std::iota(order.begin(), order.end(), begin);
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return ring.curvature[static_cast<std::size_t>(a)] <
               ring.curvature[static_cast<std::size_t>(b)];
      });
      pickEdges(ring, order);
      pickFlats(ring, order);
      for (int i = begin; i < end; ++i)
        if (ring.kind[static_cast<std::size_t>(i)] <= Kind::None)
          less_flat.push_back(static_cast<std::uint32_t>(i));
    }
    emit(ring);
  }

  bool isDynamic(const Ring& ring, int i) const {
    if (!dynamic_) return false;
    const int n = static_cast<int>(ring.index.size());
    const int lo = std::max(0, i - K_), hi = std::min(n, i + K_ + 1);
    return ring.dynamic_prefix[static_cast<std::size_t>(hi)] -
               ring.dynamic_prefix[static_cast<std::size_t>(lo)] >
           0;
  }

 private:
  void prepare(Ring& ring) {
    const std::size_t n = ring.index.size();
    ring.pos.resize(n);
    ring.segment.resize(n);
    ring.curvature.assign(n, 0.0);
    ring.picked.assign(n, 0);
    ring.kind.assign(n, Kind::None);
    ring.dynamic_prefix.assign(n + 1, 0);
    int segment = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t p = ring.index[i];
      ring.pos[i] = scan_.xyz[p];
      if (i > 0 && scan_.column[p] - scan_.column[ring.index[i - 1]] > config_.max_column_gap)
        ++segment;
      ring.segment[i] = segment;
      ring.dynamic_prefix[i + 1] = ring.dynamic_prefix[i] + (dynamic_ && (*dynamic_)[p] ? 1 : 0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const bool whole_kernel = static_cast<int>(i) >= K_ &&
                                static_cast<int>(i) + K_ < static_cast<int>(n) &&
                                ring.segment[i - static_cast<std::size_t>(K_)] ==
                                    ring.segment[i + static_cast<std::size_t>(K_)];
      if (!whole_kernel) {
        ring.picked[i] = 1;  // smoothness undefined next to a gap or the ring's ends
        ring.curvature[i] = 0.5 * config_.curvature_threshold;  // neutral; never picked anyway
        continue;
      }
      ring.curvature[i] = ringCurvature(ring.pos, i, K_);
    }
  }

  void excludeUnreliable(Ring& ring) {
    const int n = static_cast<int>(ring.index.size());
    auto mark = [&](int from, int to) {
      for (int j = std::max(0, from); j <= std::min(n - 1, to); ++j)
        ring.picked[static_cast<std::size_t>(j)] = 1;
    };
    for (int i = 0; i + 1 < n; ++i) {
      const auto u = static_cast<std::size_t>(i), v = u + 1;
      if (ring.segment[u] != ring.segment[v]) continue;
      const Eigen::Vector3f& a = ring.pos[u];
      const Eigen::Vector3f& b = ring.pos[v];
      if ((b - a).squaredNorm() <= kDepthJumpSquared) continue;
      const float da = a.norm(), db = b.norm();
      if (da > db) {
        if ((b - a * (db / da)).norm() / db < kOcclusionRatio) mark(i - K_, i);
      } else if ((b * (da / db) - a).norm() / da < kOcclusionRatio) {
        mark(i + 1, i + K_ + 1);
      }
    }
    for (int i = 1; i + 1 < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (ring.segment[u - 1] != ring.segment[u] || ring.segment[u + 1] != ring.segment[u])
        continue;
      const float limit = kGrazingFactor * ring.pos[u].squaredNorm();
      if ((ring.pos[u] - ring.pos[u - 1]).squaredNorm() > limit &&
          (ring.pos[u + 1] - ring.pos[u]).squaredNorm() > limit)
        ring.picked[u] = 1;
    }
  }

  void suppressNeighbours(Ring& ring, int i) {
    const int n = static_cast<int>(ring.index.size());
    ring.picked[static_cast<std::size_t>(i)] = 1;
    for (int l = 1; l <= K_ && i + l < n; ++l) {
      const auto j = static_cast<std::size_t>(i + l);
      if ((ring.pos[j] - ring.pos[j - 1]).squaredNorm() > kSuppressionGapSquared) break;
      ring.picked[j] = 1;
    }
    for (int l = 1; l <= K_ && i - l >= 0; ++l) {
      const auto j = static_cast<std::size_t>(i - l);
      if ((ring.pos[j] - ring.pos[j + 1]).squaredNorm() > kSuppressionGapSquared) break;
      ring.picked[j] = 1;
    }
  }

  void pickEdges(Ring& ring, const std::vector<int>& order) {
    int count = 0;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const int i = *it;
      const auto u = static_cast<std::size_t>(i);
      if (ring.curvature[u] <= config_.curvature_threshold) break;
      if (ring.picked[u]) continue;
      ++count;
      if (count > config_.less_sharp_per_sector) break;
      ring.kind[u] = count <= config_.sharp_per_sector ? Kind::Sharp : Kind::LessSharp;
      suppressNeighbours(ring, i);
    }
  }

  void pickFlats(Ring& ring, const std::vector<int>& order) {
    int count = 0;
    for (const int i : order) {
      const auto u = static_cast<std::size_t>(i);
      if (ring.curvature[u] >= config_.curvature_threshold || count >= config_.flat_per_sector)
        break;
      if (ring.picked[u]) continue;
      ++count;
      ring.kind[u] = Kind::Flat;
      suppressNeighbours(ring, i);
    }
  }

  void emit(const Ring& ring) {
    const int n = static_cast<int>(ring.index.size());
    for (int i = 0; i < n; ++i) {
      const Kind kind = ring.kind[static_cast<std::size_t>(i)];
      if (kind == Kind::None) continue;
      const std::uint32_t p = ring.index[static_cast<std::size_t>(i)];
      const std::uint16_t r = scan_.ring[p];
      if (isDynamic(ring, i)) {
        out_.discarded.add(scan_.xyz[p], scan_.time[p], r);
        if (kind == Kind::Flat)
          ++out_.discarded_planes;
        else
          ++out_.discarded_edges;
        continue;
      }
      if (kind == Kind::Sharp) out_.sharp.add(scan_.xyz[p], scan_.time[p], r);
      if (kind >= Kind::LessSharp) out_.less_sharp.add(scan_.xyz[p], scan_.time[p], r);
      if (kind == Kind::Flat) out_.flat.add(scan_.xyz[p], scan_.time[p], r);
    }
  }

  const Scan& scan_;
  const FeatureConfig& config_;
  const std::vector<std::uint8_t>* dynamic_;
  ScanFeatures& out_;
  const int K_;
};

}  // namespace

double ringCurvature(const std::vector<Eigen::Vector3f>& ring, std::size_t i, int half_width) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto k = static_cast<std::size_t>(half_width);
  for (std::size_t j = i - k; j <= i + k; ++j) sum += ring[j].cast<double>();
  sum -= static_cast<double>(2 * k + 1) * ring[i].cast<double>();
  return sum.squaredNorm();
}

ScanFeatures extractFeatures(const Scan& scan, const FeatureConfig& config,
                             const std::vector<std::uint8_t>* dynamic) {
  ScanFeatures out;
  if (scan.empty()) return out;
  std::uint16_t max_ring = 0;
  for (const auto r : scan.ring) max_ring = std::max(max_ring, r);
  std::vector<Ring> rings(static_cast<std::size_t>(max_ring) + 1);
  const float min_range2 = config.min_range_m * config.min_range_m;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f& p = scan.xyz[i];
    if (!p.allFinite() || p.squaredNorm() < min_range2) continue;
    rings[scan.ring[i]].index.push_back(static_cast<std::uint32_t>(i));
  }
  RingExtractor extractor(scan, config, dynamic, out);
  std::vector<std::uint32_t> less_flat;  // ring positions of this ring's planar candidates
  VoxelFilter less_flat_filter(static_cast<float>(config.less_flat_voxel_m));
  for (Ring& ring : rings) {
    std::stable_sort(ring.index.begin(), ring.index.end(), [&](std::uint32_t a, std::uint32_t b) {
      return scan.column[a] < scan.column[b];
    });
    less_flat.clear();
    extractor.run(ring, less_flat);
    for (const std::uint32_t pos : less_flat) {
      const int i = static_cast<int>(pos);
      const std::uint32_t p = ring.index[pos];
      if (extractor.isDynamic(ring, i)) {
        if (ring.kind[pos] != Kind::Flat) {  // flats were counted with the features
          out.discarded.add(scan.xyz[p], scan.time[p], scan.ring[p]);
          ++out.discarded_planes;
        }
        continue;
      }
      if (less_flat_filter.admit(scan.xyz[p]))
        out.less_flat.add(scan.xyz[p], scan.time[p], scan.ring[p]);
    }
  }
  return out;
}

}  // namespace dynalabel::odometry
