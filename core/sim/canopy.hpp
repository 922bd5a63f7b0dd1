#pragma once
// A tree's sparse canopy of small leaf clumps, the town's and the avenue's alike: rays pass
// between the clumps in some scans only (the foliage the labeller must not call moving).
#include <vector>

#include <Eigen/Core>

#include "core/sim/random.hpp"
#include "core/sim/shape.hpp"

namespace dynalabel::sim {

/// Adds `clumps` leaf spheres inside a flattened ball of `radius` around `centre`.
void addLeafCanopy(std::vector<Surface>& surfaces, Random& rng, const Eigen::Vector3d& centre,
                   double radius, int clumps);

}  // namespace dynalabel::sim
