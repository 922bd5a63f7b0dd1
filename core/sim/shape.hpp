#pragma once
// A simulated surface: a shape, how strongly it reflects, and whose it is.
#include <cstdint>
#include <variant>

#include "core/sim/primitives.hpp"

namespace dynalabel::sim {

using Shape = std::variant<Box, Cylinder, Sphere, Capsule>;

std::optional<Hit> intersect(const Ray& ray, const Shape& shape, double t_min, double t_max);
Aabb bounds(const Shape& shape);

struct Surface {
  Shape shape;
  double reflectivity = 0.5;  ///< 0..1, scales intensity and detection range
};

}  // namespace dynalabel::sim
