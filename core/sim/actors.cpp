#include "core/sim/actors.hpp"

#include <cmath>

namespace dynalabel::sim {
namespace {

struct Frame {
  Eigen::Vector3d base;     ///< on the ground
  Eigen::Vector3d forward;  ///< horizontal unit
  Eigen::Vector3d left;     ///< horizontal unit
  double heading = 0.0;
};

Frame frameOf(const PathMotion& path, double t, const Ground& ground) {
  const Eigen::Vector2d p = path.positionAt(t);
  const double h = path.headingAt(t);
  Frame f;
  f.base = Eigen::Vector3d(p.x(), p.y(), ground.height(p.x(), p.y()));
  f.forward = Eigen::Vector3d(std::cos(h), std::sin(h), 0.0);
  f.left = Eigen::Vector3d(-std::sin(h), std::cos(h), 0.0);
  f.heading = h;
  return f;
}

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

}  // namespace

Pedestrian::Pedestrian(std::uint16_t instance, PathMotion path, PedestrianBody body)
    : Actor(ActorKind::Pedestrian, instance), path_(std::move(path)), body_(body) {}

void Pedestrian::surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const {
  const Frame f = frameOf(path_, t, ground);
  const double H = body_.height;
  const double step_length = 0.41 * H;
  // Legs swing with the distance walked, so a person who stops stands with legs together.
  const double phase = 3.14159265358979 * path_.distanceAt(t) / step_length;
  const double swing = movingAt(t) ? body_.swing_amplitude * std::sin(phase) : 0.0;
  const double hip_h = 0.53 * H, leg = hip_h - 0.06;
  const double rho = body_.reflectivity;
  for (double side : {-1.0, 1.0}) {
    const double theta = side * swing;
    const Eigen::Vector3d hip = f.base + kUp * hip_h + side * 0.09 * f.left;
    const Eigen::Vector3d foot = hip + leg * (std::sin(theta) * f.forward - std::cos(theta) * kUp);
    out.push_back({Capsule{hip, foot, 0.075}, rho});
    // Arms swing against the legs.
    const double arm_theta = -0.7 * theta;
    const Eigen::Vector3d shoulder = f.base + kUp * (0.80 * H) + side * 0.21 * f.left;
    const Eigen::Vector3d hand =
        shoulder + 0.36 * H * (std::sin(arm_theta) * f.forward - std::cos(arm_theta) * kUp);
    out.push_back({Capsule{shoulder, hand, 0.045}, rho});
  }
  out.push_back(
      {Box{f.base + kUp * (0.685 * H), Eigen::Vector3d(0.11, 0.19, 0.125 * H), f.heading}, rho});
  out.push_back({Sphere{f.base + kUp * (0.925 * H), 0.105}, 0.6 * rho + 0.1});
}

Sphere Pedestrian::boundsAt(double t, const Ground& ground) const {
  const Frame f = frameOf(path_, t, ground);
  return {f.base + kUp * (0.5 * body_.height), 0.5 * body_.height + 0.5};
}

Cyclist::Cyclist(std::uint16_t instance, PathMotion path, double reflectivity)
    : Actor(ActorKind::Cyclist, instance), path_(std::move(path)), reflectivity_(reflectivity) {}

void Cyclist::surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const {
  const Frame f = frameOf(path_, t, ground);
  const double wheel_r = 0.34;
  const double rho = reflectivity_;
  for (double side : {-1.0, 1.0})
    out.push_back(
        {Cylinder{f.base + side * 0.55 * f.forward + kUp * wheel_r, f.left, wheel_r, 0.025}, 0.2});
  out.push_back({Box{f.base + kUp * 0.62, Eigen::Vector3d(0.5, 0.03, 0.12), f.heading}, 0.5});
  // The rider: torso, head, legs to the rotating pedals, arms to the handlebar.
  out.push_back(
      {Box{f.base + kUp * 1.18 - 0.05 * f.forward, Eigen::Vector3d(0.14, 0.18, 0.25), f.heading},
       rho});
  out.push_back({Sphere{f.base + kUp * 1.58 + 0.1 * f.forward, 0.105}, 0.6 * rho + 0.1});
  const double crank = path_.distanceAt(t) / wheel_r * 0.5;
  for (double side : {-1.0, 1.0}) {
    const double a = crank + (side > 0 ? 0.0 : 3.14159265358979);
    const Eigen::Vector3d hip = f.base + kUp * 0.95 - 0.1 * f.forward + side * 0.1 * f.left;
    const Eigen::Vector3d pedal = f.base + kUp * wheel_r +
                                  0.17 * (std::cos(a) * f.forward + std::sin(a) * kUp) +
                                  side * 0.12 * f.left;
    out.push_back({Capsule{hip, pedal, 0.07}, rho});
    const Eigen::Vector3d shoulder = f.base + kUp * 1.40 + side * 0.2 * f.left;
    const Eigen::Vector3d bar = f.base + kUp * 1.05 + 0.45 * f.forward + side * 0.25 * f.left;
    out.push_back({Capsule{shoulder, bar, 0.045}, rho});
  }
}

Sphere Cyclist::boundsAt(double t, const Ground& ground) const {
  const Frame f = frameOf(path_, t, ground);
  return {f.base + kUp * 0.9, 1.45};
}

Car::Car(std::uint16_t instance, PathMotion path, double reflectivity)
    : Actor(ActorKind::Car, instance), path_(std::move(path)), reflectivity_(reflectivity) {}

void Car::surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const {
  const Frame f = frameOf(path_, t, ground);
  out.push_back(
      {Box{f.base + kUp * 0.72, Eigen::Vector3d(2.1, 0.9, 0.38), f.heading}, reflectivity_});
  out.push_back(
      {Box{f.base + kUp * 1.36 - 0.25 * f.forward, Eigen::Vector3d(1.15, 0.8, 0.27), f.heading},
       0.12});
  for (double fx : {-1.35, 1.35})
    for (double side : {-1.0, 1.0})
      out.push_back(
          {Cylinder{f.base + fx * f.forward + side * 0.8 * f.left + kUp * 0.33, f.left, 0.33, 0.11},
           0.1});
}

Sphere Car::boundsAt(double t, const Ground& ground) const {
  const Frame f = frameOf(path_, t, ground);
  return {f.base + kUp * 0.8, 2.55};
}

MovingShape::MovingShape(std::uint16_t instance, Shape shape_at_origin, PingPongMotion motion,
                         double reflectivity)
    : Actor(ActorKind::Object, instance),
      shape_(std::move(shape_at_origin)),
      motion_(motion),
      reflectivity_(reflectivity) {
  const Aabb box = bounds(shape_);
  radius_ = 0.5 * (box.hi - box.lo).norm();
}

void MovingShape::surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const {
  Eigen::Vector3d p = motion_.positionAt(t);
  p.z() += ground.height(p.x(), p.y());
  Shape moved = shape_;
  std::visit(
      [&](auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Capsule>) {
          s.a += p;
          s.b += p;
        } else {
          s.center += p;
        }
      },
      moved);
  out.push_back({moved, reflectivity_});
}

Sphere MovingShape::boundsAt(double t, const Ground& ground) const {
  Eigen::Vector3d p = motion_.positionAt(t);
  p.z() += ground.height(p.x(), p.y());
  return {p, radius_ + 0.05};
}

}  // namespace dynalabel::sim
