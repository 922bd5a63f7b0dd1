#pragma once
// Sparse voxel grid in blocks of 16^3 voxels found through a hash map on block coordinates
// (voxblox's layout). Each voxel holds its persistent occupancy state and the per-scan marks
// the integrator needs: marks carry the scan index they belong to, so nothing is cleared
// between scans.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/voxel_key.hpp"

namespace dynalabel::occupancy {

enum class VoxelState : std::uint8_t { Unobserved = 0, Free = 1, Occupied = 2 };

struct Voxel {
  std::int32_t mark_scan = -1;       ///< scan the per-scan marks below belong to
  std::int32_t candidate_scan = -1;  ///< last scan in which it turned free -> occupied
  std::int32_t dynamic_scan = -1;    ///< last scan in which its points were labelled dynamic
  VoxelState state = VoxelState::Unobserved;
  /// Per-scan marks (kOccupiedNow | kBlockedNow | kFreedNow, valid when mark_scan matches) in
  /// the low bits, the history (kEverFree | kHeldCandidate) kept across scans in the high bits.
  std::uint8_t marks = 0;
  /// Free-space pass: scans seen free, each weighed against scans holding points (saturates).
  std::int8_t free_vote = 0;
  std::uint8_t free_streak = 0;  ///< scans observed free since it last held points (saturates)

  static constexpr std::uint8_t kOccupiedNow = 1;
  static constexpr std::uint8_t kBlockedNow = 2;
  static constexpr std::uint8_t kFreedNow = 4;
  /// Set free by a ray in either pass (known free space).
  static constexpr std::uint8_t kEverFree = 16;
  /// Turned free -> occupied after a free streak and has held points in every scan since.
  static constexpr std::uint8_t kHeldCandidate = 32;
  static constexpr std::uint8_t kHistory = kEverFree | kHeldCandidate;

  bool everFree() const { return marks & kEverFree; }
  bool heldCandidate() const { return marks & kHeldCandidate; }
  void remember(std::uint8_t history) { marks |= history; }
  void forget(std::uint8_t history) { marks &= static_cast<std::uint8_t>(~history); }

  bool has(std::uint8_t mark, std::int32_t scan) const {
    return mark_scan == scan && (marks & mark);
  }
  void mark(std::uint8_t mark, std::int32_t scan) {
    if (mark_scan != scan) {
      mark_scan = scan;
      marks &= kHistory;
    }
    marks |= mark;
  }
  /// Adds `delta` to the free-space vote, saturating.
  void vote(int delta) {
    free_vote = static_cast<std::int8_t>(std::clamp(free_vote + delta, -127, 127));
  }
  /// The free-space pass saw it hold points in more than `free_space_hits_per_free` scans for
  /// each scan it was seen free: a static surface that rays passed beside, not free space that
  /// something moved into. (Never without the vote: it stays 0.)
  bool heldMostly() const { return free_vote < 0; }
};

// A 1,000-scan sequence allocates a few million voxels: keep each at 16 bytes.
static_assert(sizeof(Voxel) == 16, "Voxel grew");

using VoxelIndex = Eigen::Vector3i;

class VoxelGrid {
 public:
  static constexpr int kBlockBits = 4;
  static constexpr int kBlockSide = 1 << kBlockBits;  // 16
  static constexpr int kBlockVoxels = kBlockSide * kBlockSide * kBlockSide;

  explicit VoxelGrid(double voxel_size);
  VoxelGrid(const VoxelGrid&) = delete;
  VoxelGrid& operator=(const VoxelGrid&) = delete;

  double voxelSize() const { return voxel_size_; }
  VoxelIndex indexOf(const Eigen::Vector3f& p) const { return voxelOf(p, inv_voxel_size_); }

  /// The voxel, allocating its block when needed. Inline: the integrator's innermost call.
  Voxel& at(const VoxelIndex& v) {
    const std::uint64_t key =
        blockKey(v.x() >> kBlockBits, v.y() >> kBlockBits, v.z() >> kBlockBits);
    Block* block = key == cached_key_ ? cached_block_ : blockFor(v, true);
    return block->voxels[voxelOffset(v)];
  }
  /// The voxel or nullptr when its block was never allocated.
  const Voxel* find(const VoxelIndex& v) const;

  /// Marks the 3 x 3 x 3 neighbourhood of v (v included).
  void markNeighbourhood(const VoxelIndex& v, std::uint8_t mark, std::int32_t scan);

  std::size_t blockCount() const { return blocks_.size(); }
  std::size_t memoryBytes() const;
  std::size_t countVoxels(VoxelState state) const;

 private:
  struct Block {
    Voxel voxels[kBlockVoxels];
  };
  static std::uint64_t blockKey(int bx, int by, int bz) { return voxelKey(bx, by, bz); }
  static std::size_t voxelOffset(const VoxelIndex& v) {
    constexpr int m = kBlockSide - 1;
    return static_cast<std::size_t>(((v.x() & m) << (2 * kBlockBits)) |
                                    ((v.y() & m) << kBlockBits) | (v.z() & m));
  }
  std::int32_t findSlot(std::uint64_t key) const;
  Block* blockFor(const VoxelIndex& v, bool allocate);
  void grow();

  double voxel_size_;
  float inv_voxel_size_;
  // Open addressing: key -> block number; empty slots hold kEmptyKey.
  static constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::vector<std::unique_ptr<Block>> blocks_;
  // One-entry cache: consecutive lookups along a ray mostly stay in one block.
  std::uint64_t cached_key_ = kEmptyKey;
  Block* cached_block_ = nullptr;
};

}  // namespace dynalabel::occupancy
