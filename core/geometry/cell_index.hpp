#pragma once
// Points grouped by the cell of a regular grid they fall in (one voxel key per cell, an
// open-addressing table of cells): radius searches look at the 27 cells around a position.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/voxel_key.hpp"

namespace dynalabel {

class CellIndex {
 public:
  /// Indexes `positions` (all of them) on cells of side `cell`.
  CellIndex(std::vector<Eigen::Vector3f> positions, float cell);

  const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
  /// Calls visit(k) for every indexed position k in the 27 cells around `p`.
  template <typename Visit>
  void forEachNear(const Eigen::Vector3f& p, Visit&& visit) const {
    const Eigen::Vector3i c = voxelOf(p, inverse_);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Cell* cell = find(voxelKey(c.x() + dx, c.y() + dy, c.z() + dz));
          if (!cell) continue;
          for (std::uint32_t k = cell->begin; k < cell->begin + cell->count; ++k)
            visit(static_cast<std::size_t>(order_[k]));
        }
  }

 private:
  struct Cell {
    std::uint64_t key = 0;
    std::uint32_t begin = 0, count = 0;  ///< count 0: an empty slot
  };
  const Cell* find(std::uint64_t key) const {
    const std::size_t mask = cells_.size() - 1;
    for (std::size_t i = slotOf(key, mask);; i = (i + 1) & mask) {
      if (cells_[i].count == 0) return nullptr;
      if (cells_[i].key == key) return &cells_[i];
    }
  }
  static std::size_t slotOf(std::uint64_t key, std::size_t mask) {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
  }

  float inverse_;
  std::vector<Eigen::Vector3f> positions_;
  std::vector<std::uint32_t> order_;  ///< positions, grouped by cell
  std::vector<Cell> cells_;
};

}  // namespace dynalabel
