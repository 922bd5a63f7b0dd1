#pragma once
// Euclidean clustering: points closer than `radius` (transitively) share a cluster.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace dynalabel::segmentation {

/// Clusters the points listed in `members`; returns one cluster id per member (0..k-1),
/// numbered in order of each cluster's first member.
std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<std::int32_t>& members, float radius);

/// Largest distance between two of the given points (exact for small sets, the bounding-box
/// diagonal beyond 256 points, where it only has to exceed a small threshold).
float clusterDiameter(const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::int32_t>& members);

}  // namespace dynalabel::segmentation
