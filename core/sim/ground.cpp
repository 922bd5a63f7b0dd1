#include "core/sim/ground.hpp"

#include <cmath>

namespace dynalabel::sim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}

double Ground::height(double x, double y) const {
  const double k = kTwoPi / wavelength;
  return slope_x * x + slope_y * y + amplitude * std::sin(k * x) * std::sin(k * y);
}

Eigen::Vector3d Ground::normal(double x, double y) const {
  const double k = kTwoPi / wavelength;
  const double gx = slope_x + amplitude * k * std::cos(k * x) * std::sin(k * y);
  const double gy = slope_y + amplitude * k * std::sin(k * x) * std::cos(k * y);
  return Eigen::Vector3d(-gx, -gy, 1.0).normalized();
}

std::optional<Hit> Ground::intersect(const Ray& ray, double t_max) const {
  const auto& o = ray.origin;
  const auto& d = ray.direction;
  // Start from the tilted plane, then Newton on f(t) = z(t) - height(x(t), y(t)).
  const double denominator = d.z() - slope_x * d.x() - slope_y * d.y();
  if (denominator > -1e-6) return std::nullopt;  // parallel to or rising above the terrain
  double t = -(o.z() - slope_x * o.x() - slope_y * o.y()) / denominator;
  if (t <= 0.0) return std::nullopt;
  const double k = kTwoPi / wavelength;
  for (int it = 0; it < 8; ++it) {
    const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
    const double f = o.z() + t * d.z() - height(x, y);
    const double gx = slope_x + amplitude * k * std::cos(k * x) * std::sin(k * y);
    const double gy = slope_y + amplitude * k * std::sin(k * x) * std::cos(k * y);
    const double df = d.z() - gx * d.x() - gy * d.y();
    if (std::abs(df) < 1e-9) break;
    const double step = f / df;
    t -= step;
    if (std::abs(step) < 1e-6) break;
  }
  if (t <= 0.0 || t >= t_max) return std::nullopt;
  const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
  if (std::abs(o.z() + t * d.z() - height(x, y)) > 1e-3) return std::nullopt;
  Hit hit;
  hit.t = t;
  hit.normal = normal(x, y);
  return hit;
}

}  // namespace dynalabel::sim
