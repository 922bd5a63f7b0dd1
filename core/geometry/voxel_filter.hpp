#pragma once
// Voxel downsampling as everyone here does it: one point per voxel, the first one seen. ICP's
// clouds, LOAM's less-flat features and the GUI's level of detail all use this.
#include <cstdint>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/voxel_key.hpp"

namespace dynalabel {

/// Admits a point when its voxel holds none yet (streaming form).
class VoxelFilter {
 public:
  explicit VoxelFilter(float voxel_m, std::size_t expected_points = 0)
      : inverse_voxel_(1.0f / voxel_m) {
    seen_.reserve(expected_points);
  }
  bool admit(const Eigen::Vector3f& p) { return seen_.insert(voxelKey(p, inverse_voxel_)).second; }

 private:
  float inverse_voxel_;
  std::unordered_set<std::uint64_t> seen_;
};

/// Indices of the first point in each voxel, in input order.
std::vector<std::uint32_t> firstPointPerVoxel(const std::vector<Eigen::Vector3f>& points,
                                              float voxel_m);

/// The first point in each voxel, in input order.
std::vector<Eigen::Vector3f> voxelDownsample(const std::vector<Eigen::Vector3f>& points,
                                             float voxel_m);

}  // namespace dynalabel
