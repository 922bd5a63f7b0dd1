#include "core/sim/shape.hpp"

namespace dynalabel::sim {

std::optional<Hit> intersect(const Ray& ray, const Shape& shape, double t_min, double t_max) {
  return std::visit([&](const auto& s) { return intersect(ray, s, t_min, t_max); }, shape);
}

Aabb bounds(const Shape& shape) {
  return std::visit([](const auto& s) { return bounds(s); }, shape);
}

}  // namespace dynalabel::sim
