#pragma once
// LOAM feature extraction (Zhang & Singh, 2014): the smoothness of every point along its ring,
// edge points where the surface bends sharply, planar points where it is smooth, with LOAM's
// exclusions (occlusion borders, beams nearly parallel to the surface) and a fixed budget per
// ring sector so features spread over the whole scan.
//
// Dynamic-object-aware LOAM (the paper, Sec. III-E): features are detected on the full cloud
// and a feature is static only if every point of its smoothness kernel is static; dynamic
// features are dropped here, so they are neither matched nor added to the map.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scan/scan.hpp"

namespace dynalabel::odometry {

struct FeatureConfig {
  int kernel_half_width = 5;       ///< neighbours each side in the smoothness sum (LOAM: 5)
  int sectors_per_ring = 6;        ///< LOAM: 6
  int sharp_per_sector = 2;        ///< edges matched in scan-to-scan
  int less_sharp_per_sector = 20;  ///< edge targets / map edges
  int flat_per_sector = 4;         ///< planes matched in scan-to-scan
  /// Squared norm of the kernel sum (m^2) above which a point is an edge, below which planar
  /// (the reference implementation's 0.1).
  double curvature_threshold = 0.1;
  float less_flat_voxel_m = 0.2f;  ///< planar targets are thinned to one per voxel
  /// A ring's returns are neighbours only when their columns are at most this far apart
  /// (dropouts); wider gaps split the ring.
  int max_column_gap = 3;
  float min_range_m = 0.5f;
};

/// Feature points as measured (sensor frame at the point's time, not deskewed), with the
/// point's time relative to the scan stamp and its ring.
struct FeatureCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> time;
  std::vector<std::uint16_t> ring;
  std::size_t size() const { return points.size(); }
  void add(const Eigen::Vector3f& p, float t, std::uint16_t r) {
    points.push_back(p);
    time.push_back(t);
    ring.push_back(r);
  }
};

struct ScanFeatures {
  FeatureCloud sharp, less_sharp, flat, less_flat;
  /// Features dropped because a point of their kernel is dynamic (dynamic-aware mode), as
  /// measured, for counting and for showing what the map left out.
  FeatureCloud discarded;
  std::size_t discarded_edges = 0;
  std::size_t discarded_planes = 0;
};

/// Extracts LOAM features. `dynamic` (one flag per point, nullptr for standard LOAM) marks the
/// points classified as dynamic.
ScanFeatures extractFeatures(const Scan& scan, const FeatureConfig& config,
                             const std::vector<std::uint8_t>* dynamic = nullptr);

/// The smoothness of point `i` of a ring given as positions in column order: the squared norm
/// of sum_j (X_j - X_i) over the `half_width` neighbours each side (LOAM's c, unnormalized).
double ringCurvature(const std::vector<Eigen::Vector3f>& ring, std::size_t i, int half_width);

}  // namespace dynalabel::odometry
