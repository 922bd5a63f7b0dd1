#include "core/sim/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace dynalabel::sim {

bool Aabb::intersects(const Eigen::Vector3d& origin, const Eigen::Vector3d& inv_dir, double t_max,
                      double& t_enter) const {
  double t0 = 0.0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - origin[k]) * inv_dir[k];
    double b = (hi[k] - origin[k]) * inv_dir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  t_enter = t0;
  return true;
}

std::optional<Hit> intersect(const Ray& ray, const Box& box, double t_min, double t_max) {
  // Into the box frame (rotation about z only).
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const Eigen::Vector3d d0 = ray.origin - box.center;
  const Eigen::Vector3d o(c * d0.x() + s * d0.y(), -s * d0.x() + c * d0.y(), d0.z());
  const Eigen::Vector3d d(c * ray.direction.x() + s * ray.direction.y(),
                          -s * ray.direction.x() + c * ray.direction.y(), ray.direction.z());
  double t0 = t_min, t1 = t_max;
  int axis = -1;
  double sign = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > box.half[k]) return std::nullopt;
      continue;
    }
    double a = (-box.half[k] - o[k]) / d[k];
    double b = (box.half[k] - o[k]) / d[k];
    double face_sign = -1.0;
    if (a > b) {
      std::swap(a, b);
      face_sign = 1.0;
    }
    if (a > t0) {
      t0 = a;
      axis = k;
      sign = face_sign;
    }
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  if (axis < 0) return std::nullopt;  // origin inside the box
  Eigen::Vector3d n_local = Eigen::Vector3d::Zero();
  n_local[axis] = sign;
  Hit hit;
  hit.t = t0;
  hit.normal = Eigen::Vector3d(c * n_local.x() - s * n_local.y(), s * n_local.x() + c * n_local.y(),
                               n_local.z());
  return hit;
}

std::optional<Hit> intersect(const Ray& ray, const Cylinder& cyl, double t_min, double t_max) {
  const Eigen::Vector3d o = ray.origin - cyl.center;
  const double od = o.dot(cyl.axis), dd = ray.direction.dot(cyl.axis);
  const Eigen::Vector3d op = o - od * cyl.axis;
  const Eigen::Vector3d dp = ray.direction - dd * cyl.axis;
  std::optional<Hit> best;
  const double a = dp.squaredNorm();
  if (a > 1e-14) {  // the side
    const double b = op.dot(dp);
    const double c = op.squaredNorm() - cyl.radius * cyl.radius;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > t_min && t < t_max && std::abs(od + t * dd) <= cyl.half_height) {
        Hit h;
        h.t = t;
        h.normal = (op + t * dp).normalized();
        best = h;
      }
    }
  }
  if (std::abs(dd) > 1e-12) {  // the caps
    for (double side : {-1.0, 1.0}) {
      const double t = (side * cyl.half_height - od) / dd;
      if (t <= t_min || t >= t_max || (best && t >= best->t)) continue;
      if ((op + t * dp).squaredNorm() <= cyl.radius * cyl.radius) {
        Hit h;
        h.t = t;
        h.normal = side * cyl.axis;
        best = h;
      }
    }
  }
  return best;
}

std::optional<Hit> intersect(const Ray& ray, const Sphere& sphere, double t_min, double t_max) {
  const Eigen::Vector3d o = ray.origin - sphere.center;
  const double b = o.dot(ray.direction);
  const double c = o.squaredNorm() - sphere.radius * sphere.radius;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t <= t_min || t >= t_max) return std::nullopt;
  Hit h;
  h.t = t;
  h.normal = (o + t * ray.direction) / sphere.radius;
  return h;
}

std::optional<Hit> intersect(const Ray& ray, const Capsule& cap, double t_min, double t_max) {
  const Eigen::Vector3d axis_full = cap.b - cap.a;
  const double length = axis_full.norm();
  if (length < 1e-9) return intersect(ray, Sphere{cap.a, cap.radius}, t_min, t_max);
  const Eigen::Vector3d axis = axis_full / length;
  Cylinder body{0.5 * (cap.a + cap.b), axis, cap.radius, 0.5 * length};
  std::optional<Hit> best;
  // The cylinder's side only; the ends are the two spheres.
  const Eigen::Vector3d o = ray.origin - body.center;
  const double od = o.dot(axis), dd = ray.direction.dot(axis);
  const Eigen::Vector3d op = o - od * axis, dp = ray.direction - dd * axis;
  const double a = dp.squaredNorm();
  if (a > 1e-14) {
    const double b = op.dot(dp), c = op.squaredNorm() - cap.radius * cap.radius;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > t_min && t < t_max && std::abs(od + t * dd) <= body.half_height) {
        Hit h;
        h.t = t;
        h.normal = (op + t * dp).normalized();
        best = h;
      }
    }
  }
  for (const auto& end : {cap.a, cap.b}) {
    const auto h = intersect(ray, Sphere{end, cap.radius}, t_min, best ? best->t : t_max);
    if (h) best = h;
  }
  return best;
}

Aabb bounds(const Box& box) {
  const double c = std::abs(std::cos(box.yaw)), s = std::abs(std::sin(box.yaw));
  const Eigen::Vector3d ext(c * box.half.x() + s * box.half.y(),
                            s * box.half.x() + c * box.half.y(), box.half.z());
  return {box.center - ext, box.center + ext};
}

Aabb bounds(const Cylinder& cyl) {
  const Eigen::Vector3d a = cyl.axis.cwiseAbs();
  const Eigen::Vector3d ext =
      a * cyl.half_height +
      cyl.radius * (Eigen::Vector3d::Ones() - a.cwiseProduct(a)).cwiseMax(0.0).cwiseSqrt();
  return {cyl.center - ext, cyl.center + ext};
}

Aabb bounds(const Sphere& s) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(s.radius);
  return {s.center - r, s.center + r};
}

Aabb bounds(const Capsule& c) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(c.radius);
  return {c.a.cwiseMin(c.b) - r, c.a.cwiseMax(c.b) + r};
}

}  // namespace dynalabel::sim
