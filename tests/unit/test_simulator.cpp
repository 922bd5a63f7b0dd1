// The simulator is the source of ground truth: its labels must say exactly what moves.
#include <map>

#include <gtest/gtest.h>

#include "core/geometry/deskew.hpp"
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
  s.world = buildTown({scenario, seed, duration});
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
  for (Scenario scenario : {Scenario::Crowd, Scenario::Mixed})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto world = buildTown({scenario, seed, 15.0});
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
