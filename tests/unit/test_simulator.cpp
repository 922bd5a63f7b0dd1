// The simulator is the source of ground truth: its labels must say exactly what moves.
#include <map>

#include <gtest/gtest.h>

#include "core/scan/deskew.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/primitives.hpp"
#include "core/sim/simulate_sequence.hpp"
#include "core/sim/world.hpp"
#include "tests/support/test_support.hpp"

namespace dynalabel::sim {
namespace {

struct Simulated {
  std::unique_ptr<World> world;
  std::unique_ptr<LidarSimulator> lidar;
};

Simulated make(Scenario scenario, std::uint64_t seed, double duration = 5.0) {
  Simulated s;
  s.world = buildTown({scenario, seed, duration, {}});
  s.lidar = std::make_unique<LidarSimulator>(*s.world, SensorModel::os1_64(), LidarNoise{}, seed);
  return s;
}

TEST(Primitives, RaysHitShapesWhereGeometrySaysTheyShould) {
  const Ray ray{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  EXPECT_NEAR(
      intersect(ray, Box{Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 1, 1), 0.0}, 0, 100)->t, 4.0,
      1e-12);
  EXPECT_NEAR(
      intersect(ray, Box{Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 1, 1), M_PI / 4}, 0, 100)->t,
      5.0 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(intersect(ray, Sphere{Eigen::Vector3d(5, 0, 0), 0.5}, 0, 100)->t, 4.5, 1e-12);
  EXPECT_NEAR(
      intersect(ray, Cylinder{Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::UnitZ(), 0.5, 1.0}, 0, 100)
          ->t,
      4.5, 1e-12);
  EXPECT_NEAR(
      intersect(ray, Capsule{Eigen::Vector3d(5, 0, -1), Eigen::Vector3d(5, 0, 1), 0.25}, 0, 100)->t,
      4.75, 1e-12);
  EXPECT_FALSE(intersect(ray, Sphere{Eigen::Vector3d(5, 2, 0), 0.5}, 0, 100));
  EXPECT_FALSE(intersect(ray, Sphere{Eigen::Vector3d(5, 0, 0), 0.5}, 0, 3.0));  // beyond t_max
  Ground g;
  g.slope_x = 0.01;
  const Ray down{Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(1, 0, -1).normalized()};
  const auto h = g.intersect(down, 100);
  ASSERT_TRUE(h);
  const Eigen::Vector3d p = down.origin + h->t * down.direction;
  EXPECT_NEAR(p.z(), g.height(p.x(), p.y()), 1e-6);
}

TEST(Simulator, MovingLabelsAreExactlyOnActorsMovingAtThatTime) {
  auto s = make(Scenario::Mixed, 3);
  std::map<std::uint16_t, const Actor*> by_instance;
  for (const auto& a : s.world->actors) by_instance[a->instance()] = a.get();
  std::size_t moving = 0, checked = 0;
  for (std::size_t k : {0u, 7u, 23u}) {
    const double stamp = 0.1 * static_cast<double>(k + 1);
    const SimulatedScan out = s.lidar->simulate(k, stamp);
    ASSERT_EQ(out.labels.size(), out.scan.size());
    for (std::size_t i = 0; i < out.scan.size(); ++i) {
      const Label l = out.labels[i];
      const std::uint16_t instance = label::instanceOf(l);
      if (instance == 0) {
        EXPECT_EQ(label::classOf(l), label::kStatic);
        continue;
      }
      ASSERT_TRUE(by_instance.count(instance));
      const Actor& actor = *by_instance[instance];
      const bool is_moving = actor.movingAt(stamp + out.scan.time[i]);
      EXPECT_EQ(label::isMoving(l), is_moving);
      if (!is_moving) {
        EXPECT_EQ(label::classOf(l),
                  actor.kind() == ActorKind::Pedestrian ? label::kPerson : label::kStatic);
      }
      moving += is_moving;
      ++checked;
    }
  }
  EXPECT_GT(moving, 1000u);
  EXPECT_GT(checked, moving / 2);
}

TEST(Simulator, StaticScenarioHasNoMovingPointsButStandingPeople) {
  auto s = make(Scenario::Static, 5);
  std::size_t persons = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    const SimulatedScan out = s.lidar->simulate(k, 0.1 * static_cast<double>(k + 1));
    for (Label l : out.labels) {
      EXPECT_FALSE(label::isMoving(l));
      persons += label::classOf(l) == label::kPerson;
    }
  }
  EXPECT_GT(persons, 0u);
}

TEST(Simulator, NobodyWalksThroughThePersonCarryingTheSensor) {
  // Centre distances kept from the carrier (town.cpp asks 1.0 m of people, 1.5 m of cyclists,
  // a metre beyond their size of shapes); the margin covers the 0.1 s between its checks.
  PopulationConfig starters;
  starters.starter_fraction = 0.5;
  for (Scenario scenario : {Scenario::Crowd, Scenario::Mixed, Scenario::Hall})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto world = buildTown(
          {scenario, seed, 15.0, scenario == Scenario::Hall ? starters : PopulationConfig{}});
      for (const auto& actor : world->actors) {
        double closest = 1e9;
        for (double t = 0.0; t <= 15.0; t += 0.02) {
          const Eigen::Vector2d carrier = world->sensor_path.poseAt(t).translation().head<2>();
          const Sphere b = actor->boundsAt(t, world->ground);
          const double size = actor->kind() == ActorKind::Object ? b.radius : 0.0;
          closest = std::min(closest, (b.center.head<2>() - carrier).norm() - size);
        }
        const double required = actor->kind() == ActorKind::Pedestrian ? 0.8
                                : actor->kind() == ActorKind::Cyclist  ? 1.2
                                : actor->kind() == ActorKind::Object   ? 0.3
                                                                       : 0.0;
        EXPECT_GE(closest, required)
            << toString(scenario) << " seed " << seed << " actor " << actor->instance();
      }
    }
}

TEST(Simulator, PopulationKnobsShapeWhoWalksAndHow) {
  PopulationConfig slow;
  slow.walker_speed_min_mps = 0.5;
  slow.walker_speed_max_mps = 0.75;
  slow.person_height_min_m = 1.95;
  slow.person_height_max_m = 2.05;
  slow.starter_fraction = 1.0;
  slow.sensor_height_m = 2.3;
  const auto world = buildTown({Scenario::Hall, 4, 12.0, slow});
  std::size_t walkers = 0, standing_first = 0;
  for (const auto& actor : world->actors) {
    const auto* p = dynamic_cast<const Pedestrian*>(actor.get());
    ASSERT_NE(p, nullptr);  // a hall holds people only
    const Sphere b = p->boundsAt(0.0, world->ground);
    EXPECT_GE(2.0 * b.radius, 1.9) << "person " << p->instance();  // encloses a 1.95-2.05 m body
    if (p->path().speed() < 0.1) continue;  // standing still for the whole sequence
    ++walkers;
    EXPECT_GE(p->path().speed(), 0.5);
    EXPECT_LE(p->path().speed(), 0.75);
    standing_first += !p->movingAt(0.5) && p->movingAt(6.0);
  }
  EXPECT_GE(walkers, 25u);
  EXPECT_GE(standing_first, walkers / 2);  // starters wait 1-4 s (unless that meets the carrier)
  const Eigen::Vector3d sensor = world->sensor_path.poseAt(0.0).translation();
  EXPECT_NEAR(sensor.z() - world->ground.height(sensor.x(), sensor.y()), 2.3, 0.1);
}

TEST(Simulator, WallsBesidePathStandNearTheWalkButNeverOnIt) {
  PopulationConfig walls;
  walls.walls_beside_path = 3;
  for (Scenario scenario : {Scenario::Crowd, Scenario::Hall})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto plain = buildTown({scenario, seed, 15.0, {}});
      const auto walled = buildTown({scenario, seed, 15.0, walls});
      const std::size_t before = plain->static_surfaces.size();
      ASSERT_EQ(walled->static_surfaces.size(), before + 3) << toString(scenario) << " " << seed;
      // The rest of the scene is drawn as without them.
      for (std::size_t k = 0; k < before; ++k)
        EXPECT_TRUE(bounds(walled->static_surfaces[k].shape)
                        .lo.isApprox(bounds(plain->static_surfaces[k].shape).lo));
      for (std::size_t k = before; k < before + 3; ++k) {
        const Box& wall = std::get<Box>(walled->static_surfaces[k].shape);
        double closest = 1e9;
        for (double t = 0.0; t <= 15.0; t += 0.02) {
          const Eigen::Vector2d d =
              walled->sensor_path.poseAt(t).translation().head<2>() - wall.center.head<2>();
          const double u = std::cos(wall.yaw) * d.x() + std::sin(wall.yaw) * d.y();
          const double v = -std::sin(wall.yaw) * d.x() + std::cos(wall.yaw) * d.y();
          closest = std::min(closest, std::hypot(std::max(std::abs(u) - wall.half.x(), 0.0),
                                                 std::max(std::abs(v) - wall.half.y(), 0.0)));
        }
        // Placed 0.7-1.5 m from a point of the path; the path, where it bends, keeps 0.6 m.
        EXPECT_GE(closest, 0.55) << toString(scenario) << " " << seed << " wall " << k;
        EXPECT_LE(closest, 1.5) << toString(scenario) << " " << seed << " wall " << k;
        EXPECT_GT(wall.half.z(), 1.0) << "taller than the sensor";
      }
    }
}

TEST(Simulator, TheHallHasACeilingAndTheDriveMovesAtVehicleSpeed) {
  auto hall = make(Scenario::Hall, 3);
  const SimulatedScan in_hall = hall.lidar->simulate(0, 0.1);
  std::size_t above = 0;
  for (std::size_t i = 0; i < in_hall.scan.size(); ++i)
    above += in_hall.scan.xyz[i].z() > 2.0 && in_hall.scan.hasReturn(i);
  EXPECT_GT(above, 5000u);  // the upper beams hit the ceiling
  PopulationConfig fast;
  fast.vehicle_speed_mps = 12.0;
  const auto avenue = buildTown({Scenario::Drive, 2, 10.0, fast});
  const Eigen::Vector3d a = avenue->sensor_path.poseAt(1.0).translation(),
                        b = avenue->sensor_path.poseAt(2.0).translation();
  EXPECT_NEAR((b - a).norm(), 12.0, 0.1);
  EXPECT_NEAR(a.z() - avenue->ground.height(a.x(), a.y()), 1.73, 0.05);
  std::size_t cars = 0, people = 0;
  for (const auto& actor : avenue->actors) {
    cars += actor->kind() == ActorKind::Car;
    people += actor->kind() == ActorKind::Pedestrian;
  }
  EXPECT_GE(cars, 3u);
  EXPECT_GE(people, 10u);
}

TEST(Simulator, IsDeterministicPerSeedAndScan) {
  auto a = make(Scenario::Crowd, 11);
  auto b = make(Scenario::Crowd, 11);
  auto c = make(Scenario::Crowd, 12);
  const SimulatedScan sa = a.lidar->simulate(4, 0.5), sb = b.lidar->simulate(4, 0.5),
                      sc = c.lidar->simulate(4, 0.5);
  ASSERT_EQ(sa.scan.size(), sb.scan.size());
  EXPECT_EQ(sa.scan.xyz, sb.scan.xyz);
  EXPECT_EQ(sa.labels, sb.labels);
  EXPECT_NE(sa.scan.xyz.size() == sc.scan.xyz.size() && sa.scan.xyz == sc.scan.xyz, true);
}

TEST(Simulator, ScansAreMotionDistortedAndDeskewingUndoesIt) {
  auto s = make(Scenario::Static, 2);
  const double stamp = 1.0;
  SimulatedScan out = s.lidar->simulate(9, stamp);
  // Exact world position of every point: its column's own sensor pose.
  std::vector<Eigen::Vector3d> exact(out.scan.size());
  for (std::size_t i = 0; i < out.scan.size(); ++i)
    exact[i] =
        s.world->sensor_path.poseAt(stamp + out.scan.time[i]) * out.scan.xyz[i].cast<double>();
  // Time increases with the column, one time per column.
  for (std::size_t i = 1; i < out.scan.size(); ++i)
    if (out.scan.column[i] > out.scan.column[i - 1]) {
      EXPECT_GT(out.scan.time[i], out.scan.time[i - 1]);
    }
  auto worst = [&](const Scan& scan) {
    std::vector<double> e;
    for (std::size_t i = 0; i < scan.size(); ++i)
      e.push_back((scan.pose * scan.xyz[i].cast<double>() - exact[i]).norm());
    std::sort(e.begin(), e.end());
    return e[e.size() * 95 / 100];
  };
  const double raw = worst(out.scan);
  // The 10 Hz trajectory a user gets, interpolated as the labeler does.
  std::vector<StampedPose> poses;
  for (int k = 0; k <= 30; ++k)
    poses.push_back({k * 100'000'000LL, s.world->sensor_path.poseAt(0.1 * k)});
  deskew(out.scan, Trajectory(poses));
  const double deskewed = worst(out.scan);
  // What remains is the 10 Hz interpolation of the gait's sway: a few centimetres.
  EXPECT_GT(raw, 0.05);
  EXPECT_LT(deskewed, 0.06);
  EXPECT_LT(deskewed, 0.5 * raw);
}

TEST(Simulator, WritesAReadableSequenceWithGroundTruth) {
  test::TempDir tmp;
  SimulationConfig config;
  config.scenario = Scenario::Crowd;
  config.scans = 3;
  config.seed = 9;
  const auto summary = simulateSequence(config, tmp.path());
  EXPECT_GT(summary.moving_points, 0u);
  const auto seq = openSequence(tmp.path().string());
  ASSERT_EQ(seq->size(), 3u);
  EXPECT_EQ(seq->info().labelled_scans, 3u);
  EXPECT_EQ(seq->info().sensor, "os1-64");
  std::size_t points = 0;
  for (std::size_t i = 0; i < 3; ++i) points += seq->readScan(i).size();
  EXPECT_EQ(points, summary.points);
}

TEST(Simulator, WritesABagWhoseIndicesMarkTheMovingPoints) {
  test::TempDir tmp;
  SimulationConfig config;
  config.scans = 2;
  config.seed = 4;
  config.format = OutputFormat::DoalsBag;
  const auto summary = simulateSequence(config, tmp.path());
  const auto seq = openSequence(summary.sequence_path);
  ASSERT_EQ(seq->size(), 2u);
  EXPECT_EQ(seq->info().labelled_scans, 2u);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto labels = seq->readLabels(i);
    ASSERT_TRUE(labels);
    for (Label l : *labels) moving += label::isMoving(l);
  }
  EXPECT_EQ(moving, summary.moving_points);
}

}  // namespace
}  // namespace dynalabel::sim
