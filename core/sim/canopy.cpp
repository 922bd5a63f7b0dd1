#include "core/sim/canopy.hpp"

#include <cmath>

namespace dynalabel::sim {

void addLeafCanopy(std::vector<Surface>& surfaces, Random& rng, const Eigen::Vector3d& centre,
                   double radius, int clumps) {
  for (int j = 0; j < clumps; ++j) {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    d.normalize();
    const double r = radius * std::cbrt(rng.uniform());
    surfaces.push_back({Sphere{centre + Eigen::Vector3d(d.x() * r, d.y() * r, 0.7 * d.z() * r),
                               rng.uniform(0.12, 0.3)},
                        0.3});
  }
}

}  // namespace dynalabel::sim
