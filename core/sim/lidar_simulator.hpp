#pragma once
// Ray-cast LiDAR: each column is measured at its own time while the sensor and the actors move,
// and its points are given in the sensor frame of that instant — raw, motion-distorted output
// like a real driver's. Ground truth per point: 251 if the object hit is moving at that time,
// 30 for a person standing still, 9 for everything else; instance = the actor's id.
#include <cstdint>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::sim {

struct LidarNoise {
  double range_sigma_m = 0.02;
  double dropout = 0.002;  ///< probability a return is lost at random
  double min_range_m = 0.3;
  double max_range_m = 120.0;  ///< for a bright surface seen head-on; dimmer ones fade earlier
};

struct SimulatedScan {
  Scan scan;      ///< returns only, ring/column/time exact
  Labels labels;  ///< ground truth per point
};

class LidarSimulator {
 public:
  LidarSimulator(const World& world, SensorModel sensor, LidarNoise noise, std::uint64_t seed);

  /// Scan `index` with its stamp at `stamp_s` seconds since the sequence start. Deterministic
  /// for (seed, index); safe to call from several threads.
  SimulatedScan simulate(std::size_t index, double stamp_s) const;

  const SensorModel& sensor() const { return sensor_; }

 private:
  const World& world_;
  SensorModel sensor_;
  LidarNoise noise_;
  std::uint64_t seed_;
  std::vector<Eigen::Vector3d> beams_;  ///< unit direction per (column, ring), sensor frame
};

}  // namespace dynalabel::sim
