#include "core/sim/motion.hpp"

#include <algorithm>
#include <cmath>

namespace dynalabel::sim {

PathMotion::PathMotion(std::vector<Waypoint> waypoints, double speed, double start_time)
    : speed_(speed) {
  double t = start_time, distance = 0.0, heading = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    Knot k;
    k.position = waypoints[i].position;
    if (i > 0) {
      const Eigen::Vector2d d = k.position - knots_.back().position;
      const double len = d.norm();
      if (len > 1e-9) heading = std::atan2(d.y(), d.x());
      t += len / speed_;
      distance += len;
    } else if (waypoints.size() > 1) {
      const Eigen::Vector2d d = waypoints[1].position - k.position;
      heading = std::atan2(d.y(), d.x());
    }
    k.arrive = t;
    k.distance = distance;
    k.heading = heading;
    t += waypoints[i].pause_s;
    k.depart = t;
    knots_.push_back(k);
  }
}

PathMotion PathMotion::startingAfter(double pause_s) const {
  PathMotion later = *this;
  for (std::size_t i = 0; i < later.knots_.size(); ++i) {
    if (i > 0) later.knots_[i].arrive += pause_s;
    later.knots_[i].depart += pause_s;
  }
  return later;
}

std::size_t PathMotion::knotAt(double t) const {
  // Index of the last knot whose arrival is at or before t.
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                   [](double v, const Knot& k) { return v < k.arrive; });
  return it == knots_.begin() ? 0 : static_cast<std::size_t>(it - knots_.begin()) - 1;
}

Eigen::Vector2d PathMotion::positionAt(double t) const {
  if (knots_.empty()) return Eigen::Vector2d::Zero();
  const std::size_t i = knotAt(t);
  const Knot& k = knots_[i];
  if (t <= k.depart || i + 1 >= knots_.size()) return k.position;
  const Knot& n = knots_[i + 1];
  const double alpha = (t - k.depart) / std::max(1e-9, n.arrive - k.depart);
  return k.position + std::clamp(alpha, 0.0, 1.0) * (n.position - k.position);
}

double PathMotion::headingAt(double t) const {
  if (knots_.empty()) return 0.0;
  const std::size_t i = knotAt(t);
  const Knot& k = knots_[i];
  if (t > k.depart && i + 1 < knots_.size()) return knots_[i + 1].heading;
  return k.heading;
}

double PathMotion::distanceAt(double t) const {
  if (knots_.empty()) return 0.0;
  const std::size_t i = knotAt(t);
  const Knot& k = knots_[i];
  if (t <= k.depart || i + 1 >= knots_.size()) return k.distance;
  const Knot& n = knots_[i + 1];
  return k.distance + std::min(t - k.depart, n.arrive - k.depart) * speed_;
}

bool PathMotion::movingAt(double t) const {
  if (knots_.size() < 2) return false;
  if (t < knots_.front().depart || t >= knots_.back().arrive) return false;
  const Knot& k = knots_[knotAt(t)];
  return t > k.depart;
}

Eigen::Vector3d PingPongMotion::positionAt(double t) const {
  const double length = (b - a).norm();
  if (length < 1e-9 || speed <= 0.0) return a;
  const double s = std::fmod(std::abs((t + phase_s) * speed), 2.0 * length);
  const double u = s <= length ? s / length : 2.0 - s / length;
  return a + u * (b - a);
}

}  // namespace dynalabel::sim
