#pragma once
// One hash key per voxel of a regular grid (21 bits per axis), for thinning point clouds.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace dynalabel {

inline std::uint64_t voxelKey(const Eigen::Vector3f& p, float inverse_voxel) {
  const auto x = static_cast<std::int64_t>(std::floor(p.x() * inverse_voxel)) & 0x1FFFFF;
  const auto y = static_cast<std::int64_t>(std::floor(p.y() * inverse_voxel)) & 0x1FFFFF;
  const auto z = static_cast<std::int64_t>(std::floor(p.z() * inverse_voxel)) & 0x1FFFFF;
  return static_cast<std::uint64_t>((x << 42) | (y << 21) | z);
}

}  // namespace dynalabel
