#pragma once
// Ray intersection with the simulator's shapes. Every shape reports the nearest hit with
// t in (t_min, t_max) and its surface normal.
#include <optional>

#include <Eigen/Core>

namespace dynalabel::sim {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  ///< unit length
};

struct Hit {
  double t = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Eigen::Vector3d center() const { return 0.5 * (lo + hi); }
  /// Slab test; returns the entry distance when the ray meets the box before t_max.
  bool intersects(const Eigen::Vector3d& origin, const Eigen::Vector3d& inv_dir, double t_max,
                  double& t_enter) const;
};

/// A box rotated about the vertical axis.
struct Box {
  Eigen::Vector3d center;
  Eigen::Vector3d half;  ///< half extents along the box's own x, y, z
  double yaw = 0.0;
};

/// A finite capped cylinder with any axis.
struct Cylinder {
  Eigen::Vector3d center;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
  double radius = 0.1;
  double half_height = 1.0;
};

struct Sphere {
  Eigen::Vector3d center;
  double radius = 0.1;
};

/// The set of points within `radius` of the segment a-b (limbs of people).
struct Capsule {
  Eigen::Vector3d a, b;
  double radius = 0.05;
};

std::optional<Hit> intersect(const Ray& ray, const Box& box, double t_min, double t_max);
std::optional<Hit> intersect(const Ray& ray, const Cylinder& cylinder, double t_min, double t_max);
std::optional<Hit> intersect(const Ray& ray, const Sphere& sphere, double t_min, double t_max);
std::optional<Hit> intersect(const Ray& ray, const Capsule& capsule, double t_min, double t_max);

Aabb bounds(const Box& box);
Aabb bounds(const Cylinder& cylinder);
Aabb bounds(const Sphere& sphere);
Aabb bounds(const Capsule& capsule);

}  // namespace dynalabel::sim
