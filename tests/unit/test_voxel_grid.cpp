#include <set>

#include <gtest/gtest.h>

#include "core/occupancy/ray_caster.hpp"
#include "core/occupancy/voxel_grid.hpp"

namespace dynalabel::occupancy {
namespace {

TEST(VoxelGrid, AllocatesBlocksOnDemandAndFindsVoxelsAnywhere) {
  VoxelGrid grid(0.3);
  EXPECT_EQ(grid.indexOf({0.31f, -0.01f, -0.6f}), VoxelIndex(1, -1, -2));
  EXPECT_EQ(grid.find({0, 0, 0}), nullptr);
  for (const VoxelIndex& v : {VoxelIndex(0, 0, 0), VoxelIndex(-1, -1, -1), VoxelIndex(15, 16, -17),
                              VoxelIndex(100000, -100000, 5)}) {
    grid.at(v).candidate_scan = v.x() + 7;
    ASSERT_NE(grid.find(v), nullptr);
    EXPECT_EQ(grid.find(v)->candidate_scan, v.x() + 7);
  }
  EXPECT_EQ(grid.blockCount(), 4u);
  for (int i = 0; i < 5000; ++i)
    grid.at({i * 16, 0, 0}).state = VoxelState::Free;  // forces rehashing
  EXPECT_EQ(grid.find({0, 0, 0})->candidate_scan, 7);
  EXPECT_EQ(grid.countVoxels(VoxelState::Free), 5000u);
}

TEST(VoxelGrid, NeighbourhoodMarksAreTheSameInsideAndAcrossBlocks) {
  VoxelGrid grid(0.3);
  for (const VoxelIndex& centre : {VoxelIndex(5, 5, 5), VoxelIndex(16, 0, -1)}) {
    grid.markNeighbourhood(centre, Voxel::kBlockedNow, 3);
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -2; dz <= 2; ++dz) {
          const VoxelIndex v = centre + VoxelIndex(dx, dy, dz);
          const bool inside = std::abs(dx) <= 1 && std::abs(dy) <= 1 && std::abs(dz) <= 1;
          const Voxel* x = grid.find(v);
          EXPECT_EQ(x && x->has(Voxel::kBlockedNow, 3), inside) << v.transpose();
          if (x) {
            EXPECT_FALSE(x->has(Voxel::kBlockedNow, 4));  // marks belong to one scan
          }
        }
  }
}

TEST(RayCaster, VisitsEveryCrossedVoxelInOrder) {
  std::vector<VoxelIndex> visited;
  castRay({0.05f, 0.05f, 0.05f}, {1.25f, 0.05f, 0.05f}, 0.3f, false, [&](const VoxelIndex& v) {
    visited.push_back(v);
    return true;
  });
  ASSERT_EQ(visited.size(), 4u);  // voxels 0..3, the end voxel 4 excluded
  for (int i = 0; i < 4; ++i) EXPECT_EQ(visited[static_cast<std::size_t>(i)], VoxelIndex(i, 0, 0));
  visited.clear();
  castRay({0.1f, 0.1f, 0.1f}, {-1.0f, 2.0f, -0.5f}, 0.3f, true, [&](const VoxelIndex& v) {
    visited.push_back(v);
    return true;
  });
  // A 6-connected walk: one axis step at a time, from the start voxel to the end voxel.
  EXPECT_EQ(visited.front(), VoxelIndex(0, 0, 0));
  EXPECT_EQ(visited.back(), VoxelIndex(-4, 6, -2));
  for (std::size_t i = 1; i < visited.size(); ++i)
    EXPECT_EQ((visited[i] - visited[i - 1]).cwiseAbs().sum(), 1);
  int count = 0;
  castRay({0, 0, 0}, {3, 0, 0}, 0.3f, false, [&](const VoxelIndex&) { return ++count < 3; });
  EXPECT_EQ(count, 3);  // stopped when asked
}

}  // namespace
}  // namespace dynalabel::occupancy
