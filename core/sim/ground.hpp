#pragma once
// The terrain: a gently tilted plane with slow undulations, intersected analytically.
#include <optional>

#include "core/sim/primitives.hpp"

namespace dynalabel::sim {

struct Ground {
  double slope_x = 0.0;      ///< dz/dx
  double slope_y = 0.0;      ///< dz/dy
  double amplitude = 0.0;    ///< metres
  double wavelength = 25.0;  ///< metres
  double reflectivity = 0.25;

  double height(double x, double y) const;
  Eigen::Vector3d normal(double x, double y) const;
  std::optional<Hit> intersect(const Ray& ray, double t_max) const;
};

}  // namespace dynalabel::sim
