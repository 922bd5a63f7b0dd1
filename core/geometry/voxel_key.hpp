#pragma once
// One hash key per cell of a regular grid (21 bits per axis, wrapping), for thinning point
// clouds, spatial hashing and sparse voxel maps.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace dynalabel {

/// Integer cell coordinates to a key; cells 2^21 apart share one.
inline std::uint64_t voxelKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kMask = 0x1FFFFF;
  return static_cast<std::uint64_t>(((x & kMask) << 42) | ((y & kMask) << 21) | (z & kMask));
}

/// Spreads a key's bits over the word (MurmurHash3's finalizer), for hash tables that index by
/// the low bits.
inline std::uint64_t mixKey(std::uint64_t key) {
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  return key;
}

inline Eigen::Vector3i voxelOf(const Eigen::Vector3f& p, float inverse_voxel) {
  return {static_cast<int>(std::floor(p.x() * inverse_voxel)),
          static_cast<int>(std::floor(p.y() * inverse_voxel)),
          static_cast<int>(std::floor(p.z() * inverse_voxel))};
}

inline std::uint64_t voxelKey(const Eigen::Vector3i& v) {
  return voxelKey(v.x(), v.y(), v.z());
}

inline std::uint64_t voxelKey(const Eigen::Vector3f& p, float inverse_voxel) {
  return voxelKey(voxelOf(p, inverse_voxel));
}

}  // namespace dynalabel
