#pragma once
// LOAM's map: edge and planar feature points in the world frame, one per voxel, and kd-trees
// over the part around the sensor for scan-to-map matching.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/registration/point_kd_tree.hpp"

namespace dynalabel::odometry {

class FeatureMap {
 public:
  FeatureMap(float edge_voxel_m, float plane_voxel_m);
  /// Adds world points; a voxel keeps the first point that reached it.
  void addEdges(const std::vector<Eigen::Vector3f>& points);
  void addPlanes(const std::vector<Eigen::Vector3f>& points);
  /// Rebuilds the search trees from the points within `radius_m` of `center`.
  void prepareLocal(const Eigen::Vector3f& center, float radius_m);

  const registration::PointKdTree& localEdges() const { return local_edges_; }
  const registration::PointKdTree& localPlanes() const { return local_planes_; }
  std::size_t edgeCount() const { return edges_.size(); }
  std::size_t planeCount() const { return planes_.size(); }
  std::vector<Eigen::Vector3f> edgePoints() const;
  std::vector<Eigen::Vector3f> planePoints() const;

 private:
  using VoxelPoints = std::unordered_map<std::uint64_t, Eigen::Vector3f>;
  static void add(VoxelPoints& voxels, float inverse_voxel,
                  const std::vector<Eigen::Vector3f>& points);
  static std::vector<Eigen::Vector3f> within(const VoxelPoints& voxels, const Eigen::Vector3f& c,
                                             float r);

  float inverse_edge_voxel_, inverse_plane_voxel_;
  VoxelPoints edges_, planes_;
  registration::PointKdTree local_edges_, local_planes_;
};

}  // namespace dynalabel::odometry
