#pragma once
// A kd-tree over a fixed cloud of 3D points (nanoflann behind a small interface), shared by
// ICP, LOAM's scan-to-scan matching and its feature map.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace dynalabel::registration {

class PointKdTree {
 public:
  PointKdTree();
  explicit PointKdTree(std::vector<Eigen::Vector3f> points);
  ~PointKdTree();
  PointKdTree(PointKdTree&&) noexcept;
  PointKdTree& operator=(PointKdTree&&) noexcept;

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  const Eigen::Vector3f& point(std::size_t i) const;
  const std::vector<Eigen::Vector3f>& points() const;

  /// Nearest point within `max_distance`: its index, or -1.
  std::int64_t nearest(const Eigen::Vector3f& p, float max_distance) const;
  /// Up to `k` nearest points, closest first; returns how many were found. `indices` and
  /// `squared_distances` are resized to that count.
  std::size_t knn(const Eigen::Vector3f& p, std::size_t k, std::vector<std::uint32_t>& indices,
                  std::vector<float>& squared_distances) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynalabel::registration
