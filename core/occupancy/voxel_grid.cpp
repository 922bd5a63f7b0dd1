#include "core/occupancy/voxel_grid.hpp"

#include <cmath>

namespace dynalabel::occupancy {
namespace {
std::size_t hashKey(std::uint64_t key) {
  return static_cast<std::size_t>(mixKey(key));
}
}  // namespace

VoxelGrid::VoxelGrid(double voxel_size)
    : voxel_size_(voxel_size),
      inv_voxel_size_(static_cast<float>(1.0 / voxel_size)),
      keys_(1024, kEmptyKey),
      values_(1024, -1) {}

std::int32_t VoxelGrid::findSlot(std::uint64_t key) const {
  const std::size_t mask = keys_.size() - 1;
  for (std::size_t i = hashKey(key) & mask;; i = (i + 1) & mask) {
    if (keys_[i] == key || keys_[i] == kEmptyKey) return static_cast<std::int32_t>(i);
  }
}

void VoxelGrid::grow() {
  std::vector<std::uint64_t> old_keys(keys_.size() * 2, kEmptyKey);
  std::vector<std::int32_t> old_values(values_.size() * 2, -1);
  old_keys.swap(keys_);
  old_values.swap(values_);
  for (std::size_t i = 0; i < old_keys.size(); ++i) {
    if (old_keys[i] == kEmptyKey) continue;
    const std::int32_t slot = findSlot(old_keys[i]);
    keys_[static_cast<std::size_t>(slot)] = old_keys[i];
    values_[static_cast<std::size_t>(slot)] = old_values[i];
  }
}

VoxelGrid::Block* VoxelGrid::blockFor(const VoxelIndex& v, bool allocate) {
  const std::uint64_t key = blockKey(v.x() >> kBlockBits, v.y() >> kBlockBits, v.z() >> kBlockBits);
  if (key == cached_key_) return cached_block_;
  std::int32_t slot = findSlot(key);
  if (keys_[static_cast<std::size_t>(slot)] == kEmptyKey) {
    if (!allocate) return nullptr;
    if (2 * (blocks_.size() + 1) > keys_.size()) {
      grow();
      slot = findSlot(key);
    }
    keys_[static_cast<std::size_t>(slot)] = key;
    values_[static_cast<std::size_t>(slot)] = static_cast<std::int32_t>(blocks_.size());
    blocks_.push_back(std::make_unique<Block>());
  }
  cached_key_ = key;
  cached_block_ = blocks_[static_cast<std::size_t>(values_[static_cast<std::size_t>(slot)])].get();
  return cached_block_;
}

const Voxel* VoxelGrid::find(const VoxelIndex& v) const {
  const std::uint64_t key = blockKey(v.x() >> kBlockBits, v.y() >> kBlockBits, v.z() >> kBlockBits);
  const std::int32_t slot = findSlot(key);
  if (keys_[static_cast<std::size_t>(slot)] == kEmptyKey) return nullptr;
  return &blocks_[static_cast<std::size_t>(values_[static_cast<std::size_t>(slot)])]
              ->voxels[voxelOffset(v)];
}

void VoxelGrid::markNeighbourhood(const VoxelIndex& v, std::uint8_t mark, std::int32_t scan) {
  constexpr int m = kBlockSide - 1;
  const VoxelIndex local(v.x() & m, v.y() & m, v.z() & m);
  if ((local.array() > 0).all() && (local.array() < m).all()) {
    // Interior of a block: one lookup, then plain offsets.
    Voxel* voxels = blockFor(v, true)->voxels;
    const std::size_t centre = voxelOffset(v);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          voxels[centre +
                 static_cast<std::size_t>((dx << (2 * kBlockBits)) + (dy << kBlockBits) + dz)]
              .mark(mark, scan);
    return;
  }
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) at(v + VoxelIndex(dx, dy, dz)).mark(mark, scan);
}

std::size_t VoxelGrid::memoryBytes() const {
  return blocks_.size() * sizeof(Block) +
         keys_.size() * (sizeof(std::uint64_t) + sizeof(std::int32_t));
}

std::size_t VoxelGrid::countVoxels(VoxelState state) const {
  std::size_t n = 0;
  for (const auto& b : blocks_)
    for (const Voxel& v : b->voxels) n += v.state == state ? 1 : 0;
  return n;
}

}  // namespace dynalabel::occupancy
