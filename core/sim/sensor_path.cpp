#include "core/sim/sensor_path.hpp"

#include <algorithm>
#include <cmath>

namespace dynalabel::sim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDeg = kTwoPi / 360.0;
}  // namespace

SensorPath::SensorPath(const SensorPathConfig& config, const Ground& ground)
    : config_(config), ground_(ground) {
  constexpr int kSteps = 4096;
  double s = 0.0;
  Eigen::Vector2d previous = loopPoint(0.0);
  for (int k = 0; k <= kSteps; ++k) {
    const double u = kTwoPi * k / kSteps;
    const Eigen::Vector2d p = loopPoint(u);
    s += (p - previous).norm();
    previous = p;
    u_table_.push_back(u);
    s_table_.push_back(s);
  }
  length_ = s;
}

Eigen::Vector2d SensorPath::loopPoint(double u) const {
  const double r = 1.0 + config_.wobble / std::max(config_.radius_x, 1.0) * std::sin(3.0 * u);
  const double a = config_.start_angle + (config_.clockwise ? -u : u);
  return config_.center +
         r * Eigen::Vector2d(config_.radius_x * std::cos(a), config_.radius_y * std::sin(a));
}

double SensorPath::parameterAtDistance(double s) const {
  s = std::fmod(s, length_);
  if (s < 0) s += length_;
  const auto it = std::lower_bound(s_table_.begin(), s_table_.end(), s);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(it - s_table_.begin()), 1,
                                                s_table_.size() - 1);
  const double a = (s - s_table_[i - 1]) / std::max(1e-12, s_table_[i] - s_table_[i - 1]);
  return u_table_[i - 1] + a * (u_table_[i] - u_table_[i - 1]);
}

Pose SensorPath::poseAt(double t) const {
  const double s = config_.speed * t;
  const double u = parameterAtDistance(s);
  const Eigen::Vector2d p = loopPoint(u);
  const Eigen::Vector2d ahead = loopPoint(parameterAtDistance(s + 0.5));
  const Eigen::Vector2d dir = (ahead - p).normalized();
  const Eigen::Vector2d lateral(-dir.y(), dir.x());
  const double w = kTwoPi * config_.step_hz;
  // Sway and yaw follow the stride (half the step frequency), bob and pitch every step.
  const Eigen::Vector2d xy = p + lateral * (config_.sway * std::sin(0.5 * w * t));
  const double z = ground_.height(xy.x(), xy.y()) + config_.height + config_.bob * std::sin(w * t);
  const double yaw =
      std::atan2(dir.y(), dir.x()) + config_.yaw_deg * kDeg * std::sin(0.5 * w * t + 0.4);
  const double roll = config_.roll_deg * kDeg * std::sin(0.5 * w * t + 1.1);
  const double pitch = config_.pitch_deg * kDeg * std::sin(w * t + 0.3);
  return poseFromXyzRpy(xy.x(), xy.y(), z, roll, pitch, yaw);
}

std::vector<Eigen::Vector2d> SensorPath::samples(double spacing) const {
  std::vector<Eigen::Vector2d> out;
  for (double s = 0.0; s < length_; s += spacing) out.push_back(loopPoint(parameterAtDistance(s)));
  return out;
}

}  // namespace dynalabel::sim
