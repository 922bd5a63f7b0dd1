// Ground removal, the two clustering stages and validation, on constructed point sets.
#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include "core/occupancy/dynamic_clusters.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/scan/range_image.hpp"
#include "core/segmentation/euclidean_clustering.hpp"
#include "core/segmentation/ground_removal.hpp"
#include "core/segmentation/range_image_clustering.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "tests/support/synthetic_scenes.hpp"

namespace dynalabel::segmentation {
namespace {

TEST(EuclideanClustering, SplitsGroupsFartherApartThanTheRadius) {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(0.1f * i, 0.0f, 0.0f);        // a chain 0.1 m apart
  for (int i = 0; i < 5; ++i) pts.emplace_back(5.0f + 0.5f * i, 0.0f, 0.0f);  // 0.5 m apart
  pts.emplace_back(20.0f, 0.0f, 0.0f);
  std::vector<std::int32_t> members(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) members[i] = static_cast<std::int32_t>(i);
  const auto ids = euclideanClusters(pts, members, 0.6f);
  EXPECT_EQ(ids[0], 0);
  EXPECT_EQ(ids[9], 0);
  EXPECT_EQ(ids[10], 1);
  EXPECT_EQ(ids[14], 1);
  EXPECT_EQ(ids[15], 2);
  EXPECT_NEAR(clusterDiameter(pts, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), 0.9f, 1e-5f);
  EXPECT_EQ(clusterDiameter(pts, {15}), 0.0f);
  EXPECT_EQ(euclideanClusters(pts, {0, 10}, 0.6f), (std::vector<std::int32_t>{0, 1}));
}

/// A sensor scan of a scene, as the labeler would prepare it (sensor at the world origin).
struct Snapshot {
  occupancy::PreparedScan scan;
  Labels truth;
};

Snapshot snapshot(test::SyntheticScene& scene, double t = 0.1) {
  sim::LidarNoise noise;
  noise.range_sigma_m = 0.01;
  noise.dropout = 0.0;
  const sim::LidarSimulator lidar(scene.world(), SensorModel::os1_64(), noise, 3);
  sim::SimulatedScan s = lidar.simulate(0, t);
  InMemorySequence seq(SensorModel::os1_64(), {s.scan}, {s.labels});
  occupancy::LabelerConfig config;
  config.max_range_m = 30.0;
  config.deskew = false;
  return {occupancy::prepareScan(seq, 0, config, Eigen::Vector3d::Zero()), s.labels};
}

std::ptrdiff_t ceilingPoints(const Snapshot& s, const GroundParams& params) {
  const auto& p = s.scan;
  const auto surface = detectGroundAndCeiling(p.points, p.in_range, p.image, p.origin, params);
  return std::count(surface.begin(), surface.end(), Surface::Ceiling);
}

TEST(GroundRemoval, FindsATiltedGroundButNotTheObjectsOnIt) {
  test::SyntheticScene scene;
  scene.world().ground.slope_x = 0.05;  // 3 degrees
  scene.addBox({6, 0, 0.75}, {1.0, 1.0, 1.5});
  scene.addBox({0, 7, 1.5}, {4.0, 0.4, 3.0});
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  GroundParams params;
  const auto surface = detectGroundAndCeiling(p.points, p.in_range, p.image, p.origin, params);
  std::size_t ground_ok = 0, ground_total = 0, object_as_ground = 0, object_total = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    const auto& q = p.points[i];
    const double ground_z = scene.world().ground.height(q.x(), q.y());
    if (q.z() < ground_z + 0.05) {
      ++ground_total;
      ground_ok += surface[i] == Surface::Ground;
    } else if (q.z() > ground_z + 0.4) {
      ++object_total;
      object_as_ground += surface[i] != Surface::None;
      if (surface[i] != Surface::None)
        std::cout << "object point as ground: " << q.transpose() << " ring " << p.scan.ring[i]
                  << "\n";
    }
  }
  EXPECT_GT(ground_ok, 0.95 * ground_total);
  EXPECT_EQ(object_as_ground, 0u);
  EXPECT_GT(object_total, 1000u);
}

TEST(GroundRemoval, APersonBesideTheSensorIsNotGroundThroughADepthJump) {
  // Between two rings, ground 15-20 m off and the top of a person a metre away pass the slope
  // test (1.5 m up over 15 m): the ground the platform stands on cannot rise that far that near.
  test::SyntheticScene empty;
  const double sensor_z = snapshot(empty).scan.origin.z();
  test::SyntheticScene scene;
  const double top = sensor_z - 0.1;
  scene.addBox({0.9, 0, top / 2}, {0.4, 0.5, top});  // shoulders just below the sensor
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  const auto surface =
      detectGroundAndCeiling(p.points, p.in_range, p.image, p.origin, GroundParams{});
  std::size_t person = 0, person_as_ground = 0, ground = 0, ground_found = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    if (p.points[i].z() > 0.4f) {
      ++person;
      person_as_ground += surface[i] != Surface::None;
    } else if (p.points[i].z() < 0.05f) {
      ++ground;
      ground_found += surface[i] == Surface::Ground;
    }
  }
  EXPECT_GT(person, 500u);
  EXPECT_EQ(person_as_ground, 0u);
  EXPECT_GT(ground_found, 0.95 * static_cast<double>(ground));
  GroundParams slope_only;
  slope_only.growth_keeps_to_plane = false;
  const auto leaked = detectGroundAndCeiling(p.points, p.in_range, p.image, p.origin, slope_only);
  std::size_t leaked_points = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i)
    leaked_points += p.in_range[i] && p.points[i].z() > 0.4f && leaked[i] != Surface::None;
  EXPECT_GT(leaked_points, 0u) << "the slope test alone lets the growth onto the person";
}

TEST(GroundRemoval, FindsACeilingAboveTheSensor) {
  test::SyntheticScene scene;
  scene.addBox({0, 0, 3.6}, {30.0, 30.0, 0.2});  // a roof 2 m above the sensor
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  const auto surface =
      detectGroundAndCeiling(p.points, p.in_range, p.image, p.origin, GroundParams{});
  std::size_t ceiling = 0, roof_points = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i] || p.points[i].z() < 3.0f) continue;
    ++roof_points;
    ceiling += surface[i] == Surface::Ceiling;
  }
  EXPECT_GT(roof_points, 1000u);
  EXPECT_GT(ceiling, 0.95 * roof_points);
}

TEST(GroundRemoval, AnOverheadSurfaceBelowDoorHeightIsNoCeiling) {
  // Heads and shoulders of a crowd around a hand-held sensor fit a plane just above it; a
  // slab 1.9 m above the ground stands in for them. The sensor is at 1.7 m.
  test::SyntheticScene scene;
  scene.addBox({0, 0, 2.0}, {30.0, 30.0, 0.2});
  const Snapshot s = snapshot(scene);
  GroundParams with_rule;  // off by default (README: rules beyond the paper)
  with_rule.ceiling_min_height_m = 2.0;
  EXPECT_GT(ceilingPoints(s, GroundParams{}), 1000) << "without the rule the slab is a ceiling";
  EXPECT_EQ(ceilingPoints(s, with_rule), 0);
}

TEST(GroundRemoval, TheUndersideOfOneObjectOverheadIsNoCeiling) {
  // A 1.2 m box lifted 2.5 m above the ground, 4 m away: flat and overhead, but it covers
  // 17 degrees of azimuth where a ceiling spans the view.
  test::SyntheticScene scene;
  scene.addBox({4, 0, 3.1}, {1.2, 1.2, 1.2});
  const Snapshot s = snapshot(scene);
  GroundParams with_rule;  // off by default (README: rules beyond the paper)
  with_rule.ceiling_min_azimuth_deg = 90.0;
  EXPECT_GT(ceilingPoints(s, GroundParams{}), 50) << "without the rule its underside is a ceiling";
  EXPECT_EQ(ceilingPoints(s, with_rule), 0);
}

TEST(RangeImageClustering, SeparatesObjectsAtDifferentDepths) {
  test::SyntheticScene scene;
  scene.addBox({5, 0, 1.0}, {0.6, 0.6, 2.0});    // a pillar ...
  scene.addBox({5.5, 0, 1.0}, {0.2, 6.0, 2.0});  // ... just in front of a wall (0.2 m gap)
  scene.addBox({-5, 0, 1.0}, {0.6, 0.6, 2.0});   // a lone pillar behind
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  std::vector<std::uint8_t> usable(p.points.size(), 1), no_growth(p.points.size(), 0);
  // Seed with one point of the front pillar.
  std::int32_t seed = -1;
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (p.in_range[i] && std::abs(p.points[i].x() - 4.7f) < 0.02f &&
        std::abs(p.points[i].z() - 1.5f) < 0.2f)
      seed = static_cast<std::int32_t>(i);
  ASSERT_GE(seed, 0);
  const auto cluster = growClustersFromSeeds(p.scan.xyz, p.range, p.image, usable, no_growth,
                                             {seed}, 10.0f, p.scan.ring, p.scan.column);
  std::size_t pillar = 0, wall = 0, other = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (cluster[i] != 0) continue;
    const auto& q = p.points[i];
    if (q.x() < 5.31f && std::abs(q.y()) < 0.31f && q.z() > 0.05f)
      ++pillar;
    else if (q.x() > 5.39f)
      ++wall;
    else
      ++other;
  }
  EXPECT_GT(pillar, 200u);
  EXPECT_EQ(wall, 0u) << "the wall 0.2 m behind is another object";
}

TEST(ClusterValidation, NeedsMostPointsToBeCandidatesAndAMinimumSize) {
  test::SyntheticScene scene;
  scene.addBox({4, 0, 0.9}, {0.5, 0.5, 1.8});
  scene.addBox({-4, 0, 0.9}, {0.5, 0.5, 1.8});
  scene.addBox({0, 4, 0.05}, {0.08, 0.08, 0.1});  // a tiny thing
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  std::vector<Surface> surface(p.points.size(), Surface::None);
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (p.in_range[i] && p.points[i].z() < 0.02f) surface[i] = Surface::Ground;
  std::vector<std::uint8_t> candidates(p.points.size(), 0);
  std::size_t front = 0, front_marked = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i] || p.points[i].z() < 0.02f) continue;
    if (p.points[i].x() > 3.0f) {  // the front box: 70 % of it candidate
      ++front;
      candidates[i] = (front % 10) < 7;
      front_marked += candidates[i];
    } else if (p.points[i].x() < -3.0f) {
      candidates[i] = (i % 10) < 4;  // the back box: 40 %
    } else if (p.points[i].y() > 3.0f) {
      candidates[i] = 1;
    }
  }
  occupancy::LabelerConfig config;
  config.min_cluster_points = 5;
  const auto seg = occupancy::segmentDynamicObjects(p, candidates, surface, config);
  std::size_t front_dynamic = 0, back_dynamic = 0, tiny_dynamic = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (seg.object[i] < 0) continue;
    if (p.points[i].x() > 3.0f)
      ++front_dynamic;
    else if (p.points[i].x() < -3.0f)
      ++back_dynamic;
    else
      ++tiny_dynamic;
  }
  EXPECT_EQ(front_dynamic, front);  // the whole object, not just its candidates
  EXPECT_EQ(back_dynamic, 0u);
  EXPECT_EQ(tiny_dynamic, 0u);  // below the seed diameter / point count
  EXPECT_EQ(seg.objects, 1u);
  EXPECT_GT(front_marked, 0u);
}

TEST(ClusterValidation, GroundJoinsAClusterOnlyWhereItsVoxelIsACandidate) {
  // A walker's feet are flagged ground but stand in voxels that were free before; the ground
  // around them was never free. The ground up to 0.6 m in front of the box stands for the feet
  // (candidates), the ground beside it for plain ground. (The OS1's lowest beam reaches the
  // ground 5.7 m out, hence the box at 8 m.)
  test::SyntheticScene scene;
  scene.addBox({8, 0, 0.9}, {0.5, 0.5, 1.8});
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  std::vector<Surface> surface(p.points.size(), Surface::None);
  std::vector<std::uint8_t> candidates(p.points.size(), 0);
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    const auto& q = p.points[i];
    if (q.z() < 0.02f) {
      surface[i] = Surface::Ground;
      candidates[i] = q.x() > 7.15f && q.x() < 7.75f && std::abs(q.y()) < 0.25f;  // the feet
    } else if (std::abs(q.x() - 8.0f) < 0.3f && std::abs(q.y()) < 0.3f) {
      candidates[i] = 1;
    }
  }
  auto groundInObject = [&](bool needs_candidate, bool candidate) {
    occupancy::LabelerConfig config;
    config.surface_border_needs_candidate = needs_candidate;
    const auto seg = occupancy::segmentDynamicObjects(p, candidates, surface, config);
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.points.size(); ++i)
      n += surface[i] == Surface::Ground && seg.object[i] >= 0 && candidates[i] == candidate;
    return n;
  };
  EXPECT_GT(groundInObject(true, true), 0u) << "the feet join";
  EXPECT_EQ(groundInObject(true, false), 0u) << "plain ground does not";
  EXPECT_GT(groundInObject(false, false), 0u) << "the paper's rule lets any border ground join";
}

TEST(ClusterValidation, PointsNextToTheGroundNeitherConfirmNorRefuteMotion) {
  // Voxels next to the ground are blocked whenever the ground beside them is seen, so a walker's
  // lowest points are never candidates. Here the ground's lowest voxels lie at -0.3..0 m (range
  // noise puts half its points below 0), so everything below 0.3 m is next to the ground.
  test::SyntheticScene scene;
  scene.addBox({8, 0, 0.9}, {0.5, 0.5, 1.8});     // a walker: 65 % above 0.3 m, none below
  scene.addBox({-8, 0, 0.9}, {0.5, 0.5, 1.8});    // static: 58 % above, all below
  scene.addBox({0, -6, 0.12}, {0.6, 0.6, 0.24});  // low and all candidates
  scene.addBox({0, 9, 0.375}, {1.2, 0.2, 0.75});  // a bench: candidates only above 0.6 m
  Snapshot s = snapshot(scene);
  const auto& p = s.scan;
  std::vector<Surface> surface(p.points.size(), Surface::None);
  std::vector<std::uint8_t> candidates(p.points.size(), 0);
  enum Box { kWalker, kStatic, kLow, kBench, kBoxes };
  std::size_t points[kBoxes] = {}, marked[kBoxes] = {};
  std::vector<int> box_of(p.points.size(), -1);
  auto boxAt = [](const Eigen::Vector3f& q) {
    if (q.z() < 0.02f) return -1;
    if (std::abs(q.x() - 8.0f) < 0.4f && std::abs(q.y()) < 0.4f) return int{kWalker};
    if (std::abs(q.x() + 8.0f) < 0.4f && std::abs(q.y()) < 0.4f) return int{kStatic};
    if (std::abs(q.x()) < 0.4f && std::abs(q.y() + 6.0f) < 0.4f) return int{kLow};
    if (std::abs(q.x()) < 0.7f && std::abs(q.y() - 9.0f) < 0.2f) return int{kBench};
    return -1;
  };
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    if (!p.in_range[i]) continue;
    const auto& q = p.points[i];
    const int box = boxAt(q);
    if (box < 0) {  // all else is ground
      surface[i] = Surface::Ground;
      continue;
    }
    const bool low = q.z() < 0.3f;
    if (box == kWalker) candidates[i] = !low && (i % 20) < 13;
    if (box == kStatic) candidates[i] = low || (i % 50) < 29;
    if (box == kLow) candidates[i] = 1;
    if (box == kBench) candidates[i] = q.z() >= 0.6f;  // above any ground's neighbours
    box_of[i] = box;
    ++points[box];
    marked[box] += candidates[i];
  }
  // The premise: over all their points, the paper's ratio rejects the walker and the bench and
  // accepts the static box; the bench's candidates, the only points of it that can be more than
  // a voxel from the ground, are fewer than half of it.
  const auto share = [&](const std::size_t* count, Box box) {
    return static_cast<double>(count[box]) / static_cast<double>(points[box]);
  };
  ASSERT_LT(share(marked, kWalker), 0.6);
  ASSERT_GE(share(marked, kStatic), 0.6);
  ASSERT_LT(share(marked, kBench), 0.5);
  ASSERT_GE(marked[kBench], 5u);
  auto dynamicPoints = [&](bool skip_ground_blocked) {
    occupancy::LabelerConfig config;
    config.validation_skips_ground_blocked = skip_ground_blocked;
    const auto seg = occupancy::segmentDynamicObjects(p, candidates, surface, config);
    std::vector<std::size_t> n(kBoxes, 0);
    for (std::size_t i = 0; i < p.points.size(); ++i)
      if (seg.object[i] >= 0 && box_of[i] >= 0) ++n[static_cast<std::size_t>(box_of[i])];
    return n;
  };
  const auto paper = dynamicPoints(false), skipping = dynamicPoints(true);
  EXPECT_EQ(paper[kWalker], 0u);
  EXPECT_GT(paper[kStatic], 0u);
  EXPECT_EQ(skipping[kWalker], points[kWalker]) << "the whole walker, its feet included";
  EXPECT_EQ(skipping[kStatic], 0u) << "candidates next to the ground do not count either";
  // Nothing above the ground's neighbours is no evidence; where most of an object lies next to
  // the ground, the paper's ratio over all of it decides: its top alone does not.
  EXPECT_GT(paper[kLow], 0u);
  EXPECT_EQ(skipping[kLow], 0u) << "candidates next to the ground alone: ground noise";
  EXPECT_EQ(paper[kBench], 0u);
  EXPECT_EQ(skipping[kBench], 0u) << "a bench is not called moving by its top alone";
}

TEST(GroundParams, TheLabelersDefaultsAreThePapersGroundParameters) {
  const GroundParams paper;
  occupancy::LabelerConfig config;
  const GroundParams from_config = config.groundParams(7);
  EXPECT_EQ(from_config.candidate_max_angle_deg, paper.candidate_max_angle_deg);
  EXPECT_EQ(from_config.ransac_threshold_m, paper.ransac_threshold_m);
  EXPECT_EQ(from_config.ransac_iterations, paper.ransac_iterations);
  EXPECT_EQ(from_config.max_slope_deg, paper.max_slope_deg);
  EXPECT_EQ(from_config.ceiling_min_height_m, paper.ceiling_min_height_m);
  EXPECT_EQ(from_config.ceiling_min_azimuth_deg, paper.ceiling_min_azimuth_deg);
  EXPECT_EQ(from_config.seed, 7u);
  config.ground_max_slope_deg = 12.0;
  EXPECT_EQ(config.groundParams(0).max_slope_deg, 12.0) << "the config's value is passed on";
}

}  // namespace
}  // namespace dynalabel::segmentation
