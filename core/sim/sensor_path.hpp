#pragma once
// A handheld sensor carried around a closed loop at walking speed, with the sway, bob and
// small rotations of a person's gait. Poses are analytic, so they are exact at every instant.
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/sim/ground.hpp"

namespace dynalabel::sim {

struct SensorPathConfig {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_x = 15.0;
  double radius_y = 10.0;
  double wobble = 1.0;       ///< metres of radial wobble, makes the loop turn unevenly
  double speed = 1.2;        ///< m/s
  double height = 1.7;       ///< above the ground
  double start_angle = 0.0;  ///< where on the loop the walk starts (radians)
  bool clockwise = false;
  double sway = 0.03;  ///< lateral sway amplitude, metres
  double bob = 0.02;   ///< vertical bob amplitude, metres
  double roll_deg = 1.5;
  double pitch_deg = 1.0;
  double yaw_deg = 2.0;
  double step_hz = 1.8;  ///< gait frequency
};

class SensorPath {
 public:
  SensorPath() = default;
  SensorPath(const SensorPathConfig& config, const Ground& ground);
  /// World <- sensor at time t (seconds since the start of the sequence).
  Pose poseAt(double t) const;
  /// Points along the loop (for keeping obstacles off the walkway).
  std::vector<Eigen::Vector2d> samples(double spacing) const;

 private:
  Eigen::Vector2d loopPoint(double u) const;
  double parameterAtDistance(double s) const;

  SensorPathConfig config_;
  Ground ground_;
  std::vector<double> u_table_, s_table_;
  double length_ = 0.0;
};

}  // namespace dynalabel::sim
