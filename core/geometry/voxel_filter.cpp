#include "core/geometry/voxel_filter.hpp"

namespace dynalabel {

std::vector<std::uint32_t> firstPointPerVoxel(const std::vector<Eigen::Vector3f>& points,
                                              float voxel_m) {
  VoxelFilter filter(voxel_m, points.size());
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (filter.admit(points[i])) kept.push_back(static_cast<std::uint32_t>(i));
  return kept;
}

std::vector<Eigen::Vector3f> voxelDownsample(const std::vector<Eigen::Vector3f>& points,
                                             float voxel_m) {
  std::vector<Eigen::Vector3f> out;
  for (const std::uint32_t i : firstPointPerVoxel(points, voxel_m)) out.push_back(points[i]);
  return out;
}

}  // namespace dynalabel
