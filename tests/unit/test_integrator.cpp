// The voxel integration rules on hand-made scans: free space, stops, blocked voxels, candidates.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/occupancy/integrator.hpp"
#include "core/occupancy/prepared_scan.hpp"

namespace dynalabel::occupancy {
namespace {

/// A scan of points given by (ring, column, range); the sensor sits at the origin.
std::unique_ptr<InMemorySequence> scanOf(const std::vector<std::tuple<int, int, float>>& pixels) {
  const SensorModel& os1 = SensorModel::os1_64();
  Scan s;
  s.stamp_ns = 100'000'000;
  for (const auto& [r, c, range] : pixels) {
    s.xyz.push_back((os1.beamDirection(r, c) * range).cast<float>());
    s.intensity.push_back(1.0f);
    s.time.push_back(0.0f);
    s.ring.push_back(static_cast<std::uint16_t>(r));
    s.column.push_back(static_cast<std::uint16_t>(c));
  }
  return std::make_unique<InMemorySequence>(os1, std::vector<Scan>{s});
}

LabelerConfig plain() {
  LabelerConfig c;
  c.max_range_m = 30.0;
  c.deskew = false;
  c.block_neighbours = false;
  return c;
}

/// The sequence's only scan, prepared in the grid frame (no offset).
PreparedScan prepared(const Sequence& sequence, const LabelerConfig& config) {
  return prepareScan(sequence, 0, config, Eigen::Vector3d::Zero());
}

VoxelState stateAt(const VoxelGrid& grid, const Eigen::Vector3f& p) {
  const Voxel* v = grid.find(grid.indexOf(p));
  return v ? v->state : VoxelState::Unobserved;
}

TEST(Integrator, RaysFreeSpaceUpToThePointAndStopAtVoxelsOccupiedNow) {
  // Column 1024 looks forward (+x). Ring 31 is about level.
  const auto seq = scanOf({{31, 1024, 6.0f}, {32, 1024, 3.0f}});
  LabelerConfig config = plain();
  config.block_discontinuities = false;
  const PreparedScan p = prepared(*seq, config);
  VoxelGrid grid(config.voxel_size_m);
  Integrator integrator(grid, config);
  integrator.integrate(p, Pass::Occupancy, 1, 0);
  const Eigen::Vector3f dir = p.points[0] / p.range[0];
  EXPECT_EQ(stateAt(grid, dir * 1.0f), VoxelState::Free);
  EXPECT_EQ(stateAt(grid, dir * 5.0f), VoxelState::Free);
  EXPECT_EQ(stateAt(grid, p.points[0]), VoxelState::Occupied);
  EXPECT_EQ(stateAt(grid, dir * 8.0f), VoxelState::Unobserved);  // behind the point: unknown
}

TEST(Integrator, ReturnsBeyondMaxRangeClearSpaceButNotTheirOwnSurface) {
  // A return 0.1 m beyond the range limit: its clearing ray must stop two voxels short of it, as
  // an integrated ray leaves its end voxel and that voxel's neighbours alone; else the surface's
  // voxel turns free and, once the surface comes into range, "occupied": a false candidate.
  LabelerConfig config = plain();
  config.max_range_m = 10.0;
  const auto seq = scanOf({{31, 1024, 10.1f}, {31, 1000, 25.0f}});
  const PreparedScan p = prepared(*seq, config);
  ASSERT_EQ(p.clearing_ends.size(), 2u);
  std::vector<float> ends;
  for (const auto& e : p.clearing_ends) ends.push_back(e.norm());
  std::sort(ends.begin(), ends.end());
  EXPECT_NEAR(ends[0], 10.1f - 2.0f * config.voxel_size_m, 1e-4f);
  EXPECT_NEAR(ends[1], 10.0f, 1e-4f);  // a far return clears up to the limit
}

TEST(Integrator, ADiscontinuityBlocksTheFarRayBeyondTheNearRange) {
  // Two neighbouring pixels: p1 at 4 m, p2 at 8 m. Along p2's ray, only the part before 4 m
  // may be freed; the voxels beyond are partially occluded by p1's surface. Columns 1023 and
  // 1024 straddle y = 0, so p2's ray passes beside p1's voxel, not through it.
  for (bool blocking : {true, false}) {
    LabelerConfig config = plain();
    config.block_discontinuities = blocking;
    const auto seq = scanOf({{31, 1023, 4.0f}, {31, 1024, 8.0f}});
    const PreparedScan p = prepared(*seq, config);
    EXPECT_EQ(p.blocked_segments.size(), blocking ? 1u : 0u);
    VoxelGrid grid(config.voxel_size_m);
    Integrator integrator(grid, config);
    integrator.integrate(p, Pass::FreeSpace, 1, 0);
    const Eigen::Vector3f dir = p.points[1] / p.range[1];
    EXPECT_EQ(stateAt(grid, dir * 3.0f), VoxelState::Free);
    EXPECT_EQ(stateAt(grid, dir * 6.0f), blocking ? VoxelState::Unobserved : VoxelState::Free)
        << blocking;
  }
}

TEST(Integrator, BlockedVoxelsKeepTheirStateAndFreeToOccupiedMakesCandidates) {
  LabelerConfig config = plain();
  VoxelGrid grid(config.voxel_size_m);
  Integrator integrator(grid, config);
  // Scan A sees a wall at 8 m: the space in front becomes free.
  const auto wall = scanOf({{31, 1024, 8.0f}});
  const PreparedScan a = prepared(*wall, config);
  integrator.integrate(a, Pass::Occupancy, 1, 0);
  // Scan B sees an object at 5 m on the same ray: a free voxel turns occupied, a candidate.
  const auto object = scanOf({{31, 1024, 5.0f}});
  const PreparedScan b = prepared(*object, config);
  integrator.integrate(b, Pass::Occupancy, 2, 1);
  EXPECT_EQ(integrator.candidatePoints(b, 1), std::vector<std::uint8_t>{1});
  // Still a candidate four scans later (window t-5..t), no longer after six.
  integrator.integrate(b, Pass::Occupancy, 3, 5);
  EXPECT_EQ(integrator.candidatePoints(b, 5), std::vector<std::uint8_t>{1});
  integrator.integrate(b, Pass::Occupancy, 4, 7);
  EXPECT_EQ(integrator.candidatePoints(b, 7), std::vector<std::uint8_t>{0});
  // Labelled dynamic at 7 and known to have been free: it stays a candidate at 8.
  integrator.markDynamic(b, {1}, 7);
  integrator.integrate(b, Pass::Occupancy, 5, 8);
  EXPECT_EQ(integrator.candidatePoints(b, 8), std::vector<std::uint8_t>{1});
  // The wall itself was seen first and never free: not a candidate.
  EXPECT_EQ(integrator.candidatePoints(a, 8), std::vector<std::uint8_t>{0});
}

TEST(Integrator, AVoxelFilledAfterAFreeStreakStaysACandidateWhileItKeepsItsPoints) {
  const auto wall = scanOf({{31, 1024, 8.0f}});
  const auto object = scanOf({{31, 1024, 5.0f}});
  const auto nothing = scanOf({});
  auto run = [&](bool hold, int free_scans, int gap_at) {
    LabelerConfig config = plain();
    config.hold_continuously_occupied = hold;
    VoxelGrid grid(config.voxel_size_m);
    Integrator integrator(grid, config);
    const PreparedScan a = prepared(*wall, config);
    const PreparedScan b = prepared(*object, config);
    const PreparedScan none = prepared(*nothing, config);
    int scan = 0;
    for (; scan < free_scans; ++scan) integrator.integrate(a, Pass::Occupancy, scan + 1, scan);
    // The object arrives and stays (an object's side sliding along itself) for 12 scans.
    for (int k = 0; k < 12; ++k, ++scan)
      integrator.integrate(k == gap_at ? none : b, Pass::Occupancy, scan + 1, scan);
    return integrator.candidatePoints(b, scan - 1)[0];
  };
  // Seen free for the candidate window (5 scans), filled for 12 > 5 scans: still a candidate.
  EXPECT_EQ(run(true, 5, -1), 1);
  EXPECT_EQ(run(false, 5, -1), 0);  // the paper's window alone has forgotten it
  // Free in one scan only, as foliage a ray passed once: the window's candidate, not held.
  EXPECT_EQ(run(true, 1, -1), 0);
  // A scan without its points ends the hold (the voxel stays occupied, so no new candidate).
  EXPECT_EQ(run(true, 5, 4), 0);
}

TEST(Integrator, AVoxelTheFreeSpacePassSawHoldPointsMostlyIsNoCandidate) {
  // A surface at 5 m holds points in `held` scans of the free-space pass; in `freed` scans rays
  // to a wall at 8 m pass through its voxel. In the occupancy pass it is seen again, on its own
  // (`freed_again` false) or after one more scan of the wall (a free in the occupancy pass).
  const auto wall = scanOf({{31, 1024, 8.0f}});
  const auto surface = scanOf({{31, 1024, 5.0f}});
  auto candidate = [&](int hits_per_free, int held, int freed, bool freed_again = false) {
    LabelerConfig config = plain();
    config.free_space_hits_per_free = hits_per_free;
    VoxelGrid grid(config.voxel_size_m);
    Integrator integrator(grid, config);
    const PreparedScan a = prepared(*wall, config);
    const PreparedScan b = prepared(*surface, config);
    int stamp = 0;
    for (int k = 0; k < held; ++k, ++stamp) integrator.integrate(b, Pass::FreeSpace, stamp, stamp);
    for (int k = 0; k < freed; ++k, ++stamp) integrator.integrate(a, Pass::FreeSpace, stamp, stamp);
    int scan = 0;
    if (freed_again) {
      integrator.integrate(b, Pass::Occupancy, stamp++, scan++);
      integrator.integrate(a, Pass::Occupancy, stamp++, scan++);
    }
    integrator.integrate(b, Pass::Occupancy, stamp, scan);
    return integrator.candidatePoints(b, scan)[0];
  };
  // A surface seen in 20 scans and passed by in 2: 2 < 20 / 8, a static surface. Neither its
  // next sight nor its sight after a free in the occupancy pass is a candidate.
  EXPECT_EQ(candidate(8, 20, 2), 0);
  EXPECT_EQ(candidate(8, 20, 2, true), 0);
  EXPECT_EQ(candidate(0, 20, 2), 1);  // the paper: once free is free
  EXPECT_EQ(candidate(0, 20, 2, true), 1);
  // An object that held the voxel for 4 scans and was gone for 20: free space it passed.
  EXPECT_EQ(candidate(8, 4, 20), 1);
  EXPECT_EQ(candidate(8, 4, 20, true), 1);
  // At the bound: one free scan per 8 held is free space, fewer is not.
  EXPECT_EQ(candidate(8, 16, 2), 1);
  EXPECT_EQ(candidate(8, 17, 2), 0);
  // The vote saturates, so the latest evidence decides: a wall seen for 400 scans and then gone
  // (knocked down) for 40 is free space.
  EXPECT_EQ(candidate(8, 400, 40), 1);
}

TEST(Integrator, VoxelsNextToCurrentPointsAreNotFreed) {
  LabelerConfig config = plain();
  config.block_neighbours = true;
  VoxelGrid grid(config.voxel_size_m);
  Integrator integrator(grid, config);
  const auto seq = scanOf({{31, 1024, 6.0f}});
  const PreparedScan p = prepared(*seq, config);
  integrator.integrate(p, Pass::FreeSpace, 1, 0);
  const Eigen::Vector3f dir = p.points[0] / p.range[0];
  EXPECT_EQ(stateAt(grid, dir * 5.0f), VoxelState::Free);
  // The voxel just in front of the point's voxel is its neighbour: blocked, left unobserved.
  const VoxelIndex end = grid.indexOf(p.points[0]);
  const VoxelIndex before = end - VoxelIndex(1, 0, 0);
  ASSERT_NE(grid.find(before), nullptr);
  EXPECT_EQ(grid.find(before)->state, VoxelState::Unobserved);
}

}  // namespace
}  // namespace dynalabel::occupancy
