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

enum class Scenario { Crowd, Mixed, Static };
Scenario parseScenario(const std::string& name);
std::string toString(Scenario scenario);

struct TownConfig {
  Scenario scenario = Scenario::Crowd;
  std::uint64_t seed = 1;
  double duration_s = 20.0;  ///< actors get paths at least this long
};

/// A small town square like the paper's simulated environment: buildings, an arcade with a
/// roof, pillars, thin poles, benches, shelves, trees with sparse canopies, parked cars; and,
/// by scenario, walking and standing pedestrians (some in groups, some pausing), cyclists,
/// cars and generic shapes moving horizontally and vertically.
std::unique_ptr<World> buildTown(const TownConfig& config);

}  // namespace dynalabel::sim
