#pragma once
// How simulated objects move: along ground paths with optional pauses (people, cyclists, cars),
// or back and forth along a 3D segment (generic shapes moving horizontally or vertically).
#include <vector>

#include <Eigen/Core>

namespace dynalabel::sim {

/// A path on the ground walked at constant speed, pausing at some waypoints.
class PathMotion {
 public:
  struct Waypoint {
    Eigen::Vector2d position;
    double pause_s = 0.0;  ///< time spent standing at this waypoint
  };
  PathMotion() = default;
  PathMotion(std::vector<Waypoint> waypoints, double speed, double start_time = 0.0);

  Eigen::Vector2d positionAt(double t) const;
  double headingAt(double t) const;   ///< radians, direction of travel (kept while paused)
  double distanceAt(double t) const;  ///< metres travelled since the start
  bool movingAt(double t) const;
  double speed() const { return speed_; }
  double endTime() const { return knots_.empty() ? 0.0 : knots_.back().depart; }
  /// The same path, begun after standing `pause_s` at its first waypoint.
  PathMotion startingAfter(double pause_s) const;

 private:
  struct Knot {
    Eigen::Vector2d position;
    double arrive = 0.0, depart = 0.0, distance = 0.0, heading = 0.0;
  };
  std::size_t knotAt(double t) const;
  std::vector<Knot> knots_;
  double speed_ = 1.0;
};

/// Back and forth between a and b at constant speed (a triangle wave).
struct PingPongMotion {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::UnitX();
  double speed = 1.0;
  double phase_s = 0.0;
  Eigen::Vector3d positionAt(double t) const;
};

}  // namespace dynalabel::sim
