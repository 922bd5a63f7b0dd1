#pragma once
// A simulated scene: terrain, static surfaces (with their BVH), moving actors and the sensor's
// walk through it.
#include <memory>
#include <string>
#include <vector>

#include "core/sim/actors.hpp"
#include "core/sim/bvh.hpp"
#include "core/sim/ground.hpp"
#include "core/sim/sensor_path.hpp"

namespace dynalabel::sim {

struct World {
  Ground ground;
  std::vector<Surface> static_surfaces;
  Bvh bvh;  ///< over static_surfaces; rebuild after changing them
  std::vector<std::unique_ptr<Actor>> actors;
  SensorPath sensor_path;

  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  void buildBvh() { bvh = Bvh(static_surfaces); }
};

/// crowd, mixed and static: the town square (a hand-held sensor); hall: an indoor hall with a
/// ceiling and a crowd with many groups; drive: a car-mounted sensor along an avenue.
enum class Scenario { Crowd, Mixed, Static, Hall, Drive };
Scenario parseScenario(const std::string& name);
std::string toString(Scenario scenario);

/// Who and what is in the scene and how they move: the defaults are the town's; other values give
/// the configurations the labeller was not tuned on.
struct PopulationConfig {
  double walker_speed_min_mps = 0.9, walker_speed_max_mps = 1.6;
  double person_height_min_m = 1.55, person_height_max_m = 1.92;
  /// Share of walkers who stand for 1-4 s where they start before they walk off.
  double starter_fraction = 0.0;
  /// Height of the sensor above the ground; 0: the scenario's own (1.6-1.8 m hand-held, 1.73 m
  /// on the car).
  double sensor_height_m = 0.0;
  double vehicle_speed_mps = 10.0;  ///< the car carrying the sensor (drive)
  /// Walls the person carrying the sensor walks past 0.7-1.5 m away, along its path (a shop
  /// front, a corridor's side): static surfaces as near as the people who pass (square, hall).
  int walls_beside_path = 0;
};

struct TownConfig {
  Scenario scenario = Scenario::Crowd;
  std::uint64_t seed = 1;
  double duration_s = 20.0;  ///< actors get paths at least this long
  PopulationConfig population;
};

/// A small town square like the paper's simulated environment: buildings, an arcade with a
/// roof, pillars, thin poles, benches, shelves, trees with sparse canopies, parked cars; and,
/// by scenario, walking and standing pedestrians (some in groups, some pausing), cyclists,
/// cars and generic shapes moving horizontally and vertically.
std::unique_ptr<World> buildTown(const TownConfig& config);

/// A car-mounted sensor driving down an avenue at `population.vehicle_speed_mps`: buildings on
/// both sides with side streets, parked cars, trees and poles, cars in both directions,
/// pedestrians and cyclists on the pavements.
std::unique_ptr<World> buildAvenue(const TownConfig& config);

}  // namespace dynalabel::sim
