#include "core/sim/sensor_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace dynalabel::sim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDeg = kTwoPi / 360.0;
}  // namespace

SensorPath::SensorPath(std::vector<Eigen::Vector2d> waypoints, bool closed, const GaitConfig& gait,
                       const Ground& ground)
    : points_(std::move(waypoints)), closed_(closed), gait_(gait), ground_(ground) {
  if (points_.size() < 2) fail("a sensor path needs at least two points");
  if (closed_) points_.push_back(points_.front());
  arc_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    arc_.push_back(arc_.back() + (points_[i] - points_[i - 1]).norm());
  length_ = arc_.back();
  if (length_ <= 0.0) fail("a sensor path needs a positive length");
}

SensorPath SensorPath::loop(const Eigen::Vector2d& center, double radius_x, double radius_y,
                            double wobble, double start_angle, bool clockwise,
                            const GaitConfig& gait, const Ground& ground) {
  constexpr int kSteps = 2048;
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < kSteps; ++k) {
    const double u = kTwoPi * k / kSteps;
    const double r = 1.0 + wobble / std::max(radius_x, 1.0) * std::sin(3.0 * u);
    const double a = start_angle + (clockwise ? -u : u);
    points.push_back(center + r * Eigen::Vector2d(radius_x * std::cos(a), radius_y * std::sin(a)));
  }
  return SensorPath(std::move(points), true, gait, ground);
}

Eigen::Vector2d SensorPath::pointAt(double s) const {
  if (closed_) {
    s = std::fmod(s, length_);
    if (s < 0) s += length_;
  } else if (s > length_) {
    // Beyond the end of an open path: keep walking straight on.
    const Eigen::Vector2d dir = (points_.back() - points_[points_.size() - 2]).normalized();
    return points_.back() + dir * (s - length_);
  }
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t i =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - arc_.begin()), 1, arc_.size() - 1);
  const double a = (s - arc_[i - 1]) / std::max(1e-12, arc_[i] - arc_[i - 1]);
  return points_[i - 1] + a * (points_[i] - points_[i - 1]);
}

Pose SensorPath::poseAt(double t) const {
  const double s = gait_.speed * t;
  const Eigen::Vector2d p = pointAt(s);
  const Eigen::Vector2d ahead = pointAt(s + 0.5);
  const Eigen::Vector2d dir = (ahead - p).normalized();
  const Eigen::Vector2d lateral(-dir.y(), dir.x());
  const double w = kTwoPi * gait_.step_hz;
  // Sway and yaw follow the stride (half the step frequency), bob and pitch every step.
  const Eigen::Vector2d xy = p + lateral * (gait_.sway * std::sin(0.5 * w * t));
  const double z = ground_.height(xy.x(), xy.y()) + gait_.height + gait_.bob * std::sin(w * t);
  const double yaw =
      std::atan2(dir.y(), dir.x()) + gait_.yaw_deg * kDeg * std::sin(0.5 * w * t + 0.4);
  const double roll = gait_.roll_deg * kDeg * std::sin(0.5 * w * t + 1.1);
  const double pitch = gait_.pitch_deg * kDeg * std::sin(w * t + 0.3);
  return poseFromXyzRpy(xy.x(), xy.y(), z, roll, pitch, yaw);
}

std::vector<Eigen::Vector2d> SensorPath::samples(double spacing) const {
  std::vector<Eigen::Vector2d> out;
  for (double s = 0.0; s < length_; s += spacing) out.push_back(pointAt(s));
  return out;
}

}  // namespace dynalabel::sim
