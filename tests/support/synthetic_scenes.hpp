#pragma once
// Small constructed scenes for the labeler's tests: a flat ground, static boxes, moving shapes
// and a straight walk, simulated with the real LiDAR simulator.
#include <memory>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::test {

class SyntheticScene {
 public:
  SyntheticScene();
  void addBox(const Eigen::Vector3d& center, const Eigen::Vector3d& size,
              double reflectivity = 0.5);
  /// A box sliding back and forth between a and b (box centres) at `speed`.
  void addMovingBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& size,
                    double speed);
  /// A person walking through `waypoints` (pausing as each says) at `speed`, `height` tall.
  void addWalker(std::vector<sim::PathMotion::Waypoint> waypoints, double speed,
                 double height = 1.75);
  /// The sensor walks from `from` towards `to` (and on) at `speed` m/s; speed 0 keeps it at `from`.
  void walk(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed = 1.2);

  /// `scans` OS1-64 scans at 10 Hz with ground truth labels.
  std::unique_ptr<InMemorySequence> simulate(std::size_t scans, double range_noise = 0.01) const;
  sim::World& world() { return *world_; }

 private:
  std::unique_ptr<sim::World> world_;
  std::uint16_t next_instance_ = 1;
};

struct MovingScore {
  std::size_t moving_truth = 0,
              moving_found = 0;  ///< true moving points and how many were labelled
  std::size_t static_points = 0, false_moving = 0;
  std::size_t false_candidates = 0;  ///< static points the integration flagged as candidates
  double recall() const {
    return moving_truth ? static_cast<double>(moving_found) / moving_truth : 1.0;
  }
  double falseRate() const {
    return static_points ? static_cast<double>(false_moving) / static_points : 0.0;
  }
};

/// Runs the labeler and compares with the ground truth (scans from `first_scan` on).
MovingScore labelAndScore(const Sequence& sequence, const occupancy::LabelerConfig& config,
                          std::size_t first_scan = 0);

}  // namespace dynalabel::test
