#include "core/geometry/cell_index.hpp"

#include <algorithm>
#include <numeric>

namespace dynalabel {

CellIndex::CellIndex(std::vector<Eigen::Vector3f> positions, float cell)
    : inverse_(1.0f / cell), positions_(std::move(positions)) {
  std::vector<std::uint64_t> key(positions_.size());
  for (std::size_t i = 0; i < positions_.size(); ++i) key[i] = voxelKey(positions_[i], inverse_);
  order_.resize(positions_.size());
  std::iota(order_.begin(), order_.end(), 0u);
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  std::size_t capacity = 16;
  while (capacity < 2 * positions_.size()) capacity <<= 1;
  cells_.assign(capacity, Cell{});
  const std::size_t mask = capacity - 1;
  for (std::size_t k = 0; k < order_.size();) {
    const std::uint64_t kk = key[order_[k]];
    std::size_t end = k;
    while (end < order_.size() && key[order_[end]] == kk) ++end;
    std::size_t i = slotOf(kk, mask);
    while (cells_[i].count != 0) i = (i + 1) & mask;
    cells_[i] = {kk, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(end - k)};
    k = end;
  }
}

}  // namespace dynalabel
