#pragma once
// A handheld sensor carried along a path at walking speed, with the sway, bob and small
// rotations of a person's gait. Poses are analytic, so they are exact at every instant.
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/sim/ground.hpp"

namespace dynalabel::sim {

struct GaitConfig {
  double speed = 1.2;   ///< m/s
  double height = 1.7;  ///< above the ground
  double sway = 0.03;   ///< lateral sway amplitude, metres
  double bob = 0.02;    ///< vertical bob amplitude, metres
  double roll_deg = 1.5;
  double pitch_deg = 1.0;
  double yaw_deg = 2.0;
  double step_hz = 1.8;  ///< gait frequency
};

class SensorPath {
 public:
  SensorPath() = default;
  /// Walks `waypoints` (a polyline; `closed` joins its ends and walks it repeatedly).
  SensorPath(std::vector<Eigen::Vector2d> waypoints, bool closed, const GaitConfig& gait,
             const Ground& ground);
  /// A smooth closed loop: an ellipse with radial wobble, walked from `start_angle`.
  static SensorPath loop(const Eigen::Vector2d& center, double radius_x, double radius_y,
                         double wobble, double start_angle, bool clockwise, const GaitConfig& gait,
                         const Ground& ground);

  /// World <- sensor at time t (seconds since the start of the sequence).
  Pose poseAt(double t) const;
  /// Points along the path (for keeping obstacles off the walkway).
  std::vector<Eigen::Vector2d> samples(double spacing) const;
  double length() const { return length_; }

 private:
  Eigen::Vector2d pointAt(double s) const;  ///< position at arc length s

  std::vector<Eigen::Vector2d> points_;
  std::vector<double> arc_;  ///< arc length at each point
  bool closed_ = false;
  GaitConfig gait_;
  Ground ground_;
  double length_ = 0.0;
};

}  // namespace dynalabel::sim
