// The drive scenario: a car carries a 64-beam LiDAR down a long avenue, the way KITTI and
// SemanticKITTI were recorded. Long enough for any sequence (it grows with the duration), so a
// 2,000-scan drive covers new ground all the way.
#include <algorithm>
#include <cmath>

#include "core/sim/canopy.hpp"
#include "core/sim/random.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::sim {
namespace {

constexpr double kLane_m = 3.5;      ///< two lanes each way: |y| < 7
constexpr double kKerb_m = 7.0;      ///< where the pavement starts
constexpr double kPavement_m = 4.5;  ///< pavement width
constexpr double kOwnLaneY_m = -0.5 * kLane_m;
constexpr double kCarClearance_m = 6.0;  ///< kept ahead of and behind the car with the sensor

class AvenueBuilder {
 public:
  AvenueBuilder(const TownConfig& config, World& world)
      : config_(config), world_(world), rng_(config.seed, 0xA7E17E) {}

  void build() {
    const double speed = config_.population.vehicle_speed_mps;
    length_ = speed * config_.duration_s + 120.0;
    world_.ground.slope_x = rng_.uniform(-0.01, 0.01);
    world_.ground.amplitude = rng_.uniform(0.01, 0.04);
    world_.ground.wavelength = rng_.uniform(30.0, 60.0);
    world_.ground.reflectivity = 0.2;

    GaitConfig car;  // a car's ride: no sway, small pitch and roll from the road
    car.speed = speed;
    car.height =
        config_.population.sensor_height_m > 0.0 ? config_.population.sensor_height_m : 1.73;
    car.sway = 0.0;
    car.bob = 0.01;
    car.roll_deg = 0.3;
    car.pitch_deg = 0.3;
    car.yaw_deg = 0.2;
    car.step_hz = 1.1;
    world_.sensor_path =
        SensorPath({{0.0, kOwnLaneY_m}, {length_, kOwnLaneY_m}}, false, car, world_.ground);

    addKerbsAndBuildings();
    addParkedCarsTreesAndPoles();
    world_.buildBvh();
    addTraffic();
    addPeople();
  }

 private:
  double groundAt(double x, double y) const { return world_.ground.height(x, y); }
  void addBox(double x, double y, double sx, double sy, double z0, double sz, double rho) {
    world_.static_surfaces.push_back({Box{Eigen::Vector3d(x, y, groundAt(x, y) + z0 + 0.5 * sz),
                                          Eigen::Vector3d(0.5 * sx, 0.5 * sy, 0.5 * sz), 0.0},
                                      rho});
  }
  std::uint16_t nextInstance() { return next_instance_++; }
  /// Where the sensor's car is along the avenue at time t.
  double egoX(double t) const { return config_.population.vehicle_speed_mps * t; }

  void addKerbsAndBuildings() {
    for (const double side : {-1.0, 1.0}) {
      double x = -60.0;
      while (x < length_) {
        const bool street = rng_.chance(0.12);  // a side street: no kerb, no building
        const double width = street ? rng_.uniform(10.0, 16.0) : rng_.uniform(8.0, 30.0);
        if (!street) {
          addBox(x + 0.5 * width, side * (kKerb_m + 0.15), width, 0.3, -0.1, 0.25, 0.3);  // kerb
          const double setback = rng_.uniform(0.0, 4.0), depth = rng_.uniform(8.0, 16.0);
          addBox(x + 0.5 * width, side * (kKerb_m + kPavement_m + setback + 0.5 * depth),
                 width - 0.5, depth, -0.5, rng_.uniform(6.0, 22.0), rng_.uniform(0.3, 0.7));
        } else {
          streets_.push_back(x + 0.5 * width);
        }
        x += width;
      }
    }
  }

  void addParkedCarsTreesAndPoles() {
    for (const double side : {-1.0, 1.0}) {
      for (double x = -50.0; x < length_; x += rng_.uniform(5.5, 12.0)) {
        if (rng_.chance(0.45) || nearStreet(x, 8.0)) continue;
        const double y = side * (kKerb_m - 1.1);
        addBox(x, y, 4.3, 1.8, 0.3, 0.8, rng_.uniform(0.3, 0.8));  // body
        addBox(x - 0.3, y, 2.3, 1.6, 1.1, 0.5, 0.12);              // cabin, dark glass
      }
      for (double x = -50.0; x < length_; x += rng_.uniform(9.0, 20.0)) {
        const double y = side * (kKerb_m + 1.0);
        if (rng_.chance(0.5)) {
          world_.static_surfaces.push_back(
              {Cylinder{Eigen::Vector3d(x, y, groundAt(x, y) + 2.0), Eigen::Vector3d::UnitZ(),
                        rng_.uniform(0.04, 0.09), 2.0},
               0.6});  // a lamp or sign pole
          continue;
        }
        const double trunk = rng_.uniform(2.0, 3.0), r = rng_.uniform(1.5, 2.5);
        world_.static_surfaces.push_back(
            {Cylinder{Eigen::Vector3d(x, y, groundAt(x, y) + 0.5 * trunk), Eigen::Vector3d::UnitZ(),
                      rng_.uniform(0.12, 0.22), 0.5 * trunk},
             0.35});
        const Eigen::Vector3d c(x, y, groundAt(x, y) + trunk + 0.8 * r);
        addLeafCanopy(world_.static_surfaces, rng_, c, r, rng_.uniformInt(40, 70));
      }
    }
  }

  bool nearStreet(double x, double margin) const {
    return std::any_of(streets_.begin(), streets_.end(),
                       [&](double s) { return std::abs(s - x) < margin; });
  }

  /// Cars in the other three lanes (never in the sensor's own), each at its own speed, some
  /// stopping for a while; the lane beside the sensor's keeps clear of its car.
  void addTraffic() {
    const double end = config_.duration_s + 5.0;
    for (const double lane : {kOwnLaneY_m - kLane_m, -kOwnLaneY_m, -kOwnLaneY_m + kLane_m}) {
      const bool with_us = lane < 0.0;
      for (double x0 = -60.0; x0 < length_; x0 += rng_.uniform(25.0, 70.0)) {
        Random rng(config_.seed, 3000 + next_instance_);
        const double speed = rng.uniform(6.0, 15.0);
        const double dir = with_us ? 1.0 : -1.0;
        std::vector<PathMotion::Waypoint> waypoints{{{x0, lane}, 0.0}};
        double x = x0;
        for (double t = 0.0; t < end;) {
          const double leg = rng.uniform(40.0, 150.0);
          const double pause = rng.chance(0.15) ? rng.uniform(1.0, 5.0) : 0.0;  // lights
          x += dir * leg;
          t += leg / speed + pause;
          waypoints.push_back({{x, lane}, pause});
        }
        PathMotion path(std::move(waypoints), speed);
        if (with_us && passesTooClose(path, kCarClearance_m)) continue;
        world_.actors.push_back(
            std::make_unique<Car>(nextInstance(), std::move(path), rng.uniform(0.3, 0.8)));
      }
    }
  }

  /// A car in the next lane may not sit beside the sensor's car: it would hide half the view.
  bool passesTooClose(const PathMotion& path, double clearance) const {
    for (double t = 0.0; t < config_.duration_s; t += 0.2)
      if (std::abs(path.positionAt(t).x() - egoX(t)) < clearance) return true;
    return false;
  }

  void addPeople() {
    const double end = config_.duration_s + 5.0;
    const PopulationConfig& pop = config_.population;
    for (const double side : {-1.0, 1.0}) {
      for (double x0 = -40.0; x0 < length_; x0 += rng_.uniform(6.0, 25.0)) {
        Random rng(config_.seed, 1000 + next_instance_);
        const double y = side * (kKerb_m + rng.uniform(0.8, kPavement_m - 0.5));
        if (rng.chance(0.15)) {  // a cyclist on the kerb edge
          const double dir = rng.chance(0.5) ? 1.0 : -1.0, speed = rng.uniform(3.5, 6.0);
          const double y_bike = side * (kKerb_m + 0.6);
          world_.actors.push_back(std::make_unique<Cyclist>(
              nextInstance(),
              PathMotion({{{x0, y_bike}, 0.0}, {{x0 + dir * speed * end, y_bike}, 0.0}}, speed),
              rng.uniform(0.2, 0.6)));
          continue;
        }
        const double speed = rng.uniform(pop.walker_speed_min_mps, pop.walker_speed_max_mps);
        std::vector<PathMotion::Waypoint> waypoints{{{x0, y}, 0.0}};
        double x = x0;
        for (double t = 0.0; t < end;) {
          const double leg = rng.uniform(5.0, 30.0) * (rng.chance(0.5) ? 1.0 : -1.0);
          const double pause = rng.chance(0.2) ? rng.uniform(1.0, 6.0) : 0.0;
          x += leg;
          t += std::abs(leg) / speed + pause;
          waypoints.push_back({{x, y}, pause});
        }
        PathMotion path(std::move(waypoints), speed);
        Random starter(config_.seed, 7000 + next_instance_);
        if (pop.starter_fraction > 0.0 && starter.chance(pop.starter_fraction))
          path = path.startingAfter(starter.uniform(1.0, 4.0));
        PedestrianBody body{rng.uniform(pop.person_height_min_m, pop.person_height_max_m),
                            rng.uniform(0.15, 0.6), rng.uniform(0.35, 0.5)};
        world_.actors.push_back(
            std::make_unique<Pedestrian>(nextInstance(), std::move(path), body));
      }
    }
  }

  const TownConfig& config_;
  World& world_;
  Random rng_;
  double length_ = 0.0;
  std::vector<double> streets_;
  std::uint16_t next_instance_ = 1;
};

}  // namespace

std::unique_ptr<World> buildAvenue(const TownConfig& config) {
  auto world = std::make_unique<World>();
  AvenueBuilder(config, *world).build();
  return world;
}

}  // namespace dynalabel::sim
