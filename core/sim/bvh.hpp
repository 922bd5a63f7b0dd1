#pragma once
// Bounding volume hierarchy over static surfaces, so a ray tests a handful of shapes instead of
// all of them.
#include <cstdint>
#include <vector>

#include "core/sim/shape.hpp"

namespace dynalabel::sim {

struct SurfaceHit {
  Hit hit;
  std::int32_t surface = -1;  ///< index into the surfaces given to the Bvh
};

class Bvh {
 public:
  Bvh() = default;
  explicit Bvh(const std::vector<Surface>& surfaces);

  /// Nearest hit before t_max, or surface == -1.
  SurfaceHit intersect(const Ray& ray, double t_max) const;

 private:
  struct Node {
    Aabb box;
    std::int32_t left = -1;  ///< child index, or -1 for a leaf
    std::int32_t right = -1;
    std::int32_t first = 0;  ///< leaf: range in order_
    std::int32_t count = 0;
  };
  std::int32_t build(std::vector<std::int32_t>& items, std::int32_t begin, std::int32_t end,
                     const std::vector<Aabb>& boxes);

  const std::vector<Surface>* surfaces_ = nullptr;
  std::vector<Node> nodes_;
  std::vector<std::int32_t> order_;
};

}  // namespace dynalabel::sim
