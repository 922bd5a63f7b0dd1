#include "core/odometry/feature_map.hpp"

#include "core/geometry/voxel_key.hpp"

#include "core/odometry/feature_cloud_ops.hpp"

namespace dynalabel::odometry {

FeatureMap::FeatureMap(float edge_voxel_m, float plane_voxel_m)
    : inverse_edge_voxel_(1.0f / edge_voxel_m), inverse_plane_voxel_(1.0f / plane_voxel_m) {}

void FeatureMap::add(VoxelPoints& voxels, float inverse_voxel,
                     const std::vector<Eigen::Vector3f>& points) {
  for (const auto& p : points) voxels.try_emplace(voxelKey(p, inverse_voxel), p);
}

void FeatureMap::addEdges(const std::vector<Eigen::Vector3f>& points) {
  add(edges_, inverse_edge_voxel_, points);
}

void FeatureMap::addPlanes(const std::vector<Eigen::Vector3f>& points) {
  add(planes_, inverse_plane_voxel_, points);
}

std::vector<Eigen::Vector3f> FeatureMap::within(const VoxelPoints& voxels, const Eigen::Vector3f& c,
                                                float r) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(voxels.size());
  const float r2 = r * r;
  for (const auto& [key, p] : voxels)
    if ((p - c).squaredNorm() <= r2) out.push_back(p);
  return out;
}

void FeatureMap::prepareLocal(const Eigen::Vector3f& center, float radius_m) {
  local_edges_ = registration::PointKdTree(within(edges_, center, radius_m));
  local_planes_ = registration::PointKdTree(within(planes_, center, radius_m));
}

std::vector<Eigen::Vector3f> FeatureMap::edgePoints() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(edges_.size());
  for (const auto& [key, p] : edges_) out.push_back(p);
  return out;
}

std::vector<Eigen::Vector3f> FeatureMap::planePoints() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(planes_.size());
  for (const auto& [key, p] : planes_) out.push_back(p);
  return out;
}

}  // namespace dynalabel::odometry
