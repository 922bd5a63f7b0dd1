#pragma once
// One LiDAR sweep as a structure of arrays. Points keep the order of their source file, so
// indices stay valid for labels and ground-truth files. A point with no return (range 0) keeps
// its slot where the format has one (organized Ouster clouds).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.hpp"

namespace dynalabel {

struct Scan {
  std::int64_t stamp_ns = 0;     ///< time of `pose` (sweep start for Ouster, mid-sweep for KITTI)
  Pose pose = Pose::Identity();  ///< world <- sensor at stamp_ns
  std::vector<Eigen::Vector3f> xyz;  ///< sensor frame, metres
  std::vector<float> intensity;
  std::vector<float> time;            ///< seconds relative to stamp_ns
  std::vector<std::uint16_t> ring;    ///< range-image row, 0 = top beam
  std::vector<std::uint16_t> column;  ///< range-image column, increasing with time in the sweep

  std::size_t size() const { return xyz.size(); }
  bool empty() const { return xyz.empty(); }
  void resize(std::size_t n);
  void reserve(std::size_t n);
  float range(std::size_t i) const { return xyz[i].norm(); }
  bool hasReturn(std::size_t i) const { return xyz[i].squaredNorm() > 0.0f; }
  std::size_t countReturns() const;
  /// True when every array has one entry per point.
  bool consistent() const;
};

}  // namespace dynalabel
