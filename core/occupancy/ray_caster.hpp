#pragma once
// 3D digital differential analyser (Amanatides & Woo): visits every voxel a segment crosses,
// in order from its start.
#include <cmath>
#include <limits>

#include "core/occupancy/voxel_grid.hpp"

namespace dynalabel::occupancy {

/// Calls visit(voxel) for each voxel from the one holding `from` up to the one holding `to`,
/// that last one included only when `include_end`. Stops early when visit returns false.
template <typename Visit>
void castRay(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float voxel_size,
             bool include_end, Visit&& visit) {
  const float inv = 1.0f / voxel_size;
  const Eigen::Vector3f a = from * inv, b = to * inv;
  VoxelIndex v(static_cast<int>(std::floor(a.x())), static_cast<int>(std::floor(a.y())),
               static_cast<int>(std::floor(a.z())));
  const VoxelIndex end(static_cast<int>(std::floor(b.x())), static_cast<int>(std::floor(b.y())),
                       static_cast<int>(std::floor(b.z())));
  const Eigen::Vector3f d = b - a;
  int step[3];
  float t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0.0f) {
      step[k] = 1;
      t_delta[k] = 1.0f / d[k];
      t_max[k] = (static_cast<float>(v[k]) + 1.0f - a[k]) * t_delta[k];
    } else if (d[k] < 0.0f) {
      step[k] = -1;
      t_delta[k] = -1.0f / d[k];
      t_max[k] = (a[k] - static_cast<float>(v[k])) * t_delta[k];
    } else {
      step[k] = 0;
      t_delta[k] = std::numeric_limits<float>::infinity();
      t_max[k] = std::numeric_limits<float>::infinity();
    }
  }
  // Bounded by the number of voxel boundaries the segment crosses (guards rounding).
  const int max_steps =
      std::abs(end.x() - v.x()) + std::abs(end.y() - v.y()) + std::abs(end.z() - v.z());
  for (int i = 0; i < max_steps; ++i) {
    if (!visit(v)) return;
    const int k =
        (t_max[0] < t_max[1]) ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    v[k] += step[k];
    t_max[k] += t_delta[k];
  }
  if (include_end) visit(v);
}

}  // namespace dynalabel::occupancy
