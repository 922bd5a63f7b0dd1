#pragma once
// Everything that can move in the simulated town. An actor is a set of shapes at each instant;
// it knows whether it is moving then, which decides its ground-truth label.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/sim/ground.hpp"
#include "core/sim/motion.hpp"
#include "core/sim/shape.hpp"

namespace dynalabel::sim {

enum class ActorKind { Pedestrian, Cyclist, Car, Object };

class Actor {
 public:
  Actor(ActorKind kind, std::uint16_t instance) : kind_(kind), instance_(instance) {}
  virtual ~Actor() = default;

  /// Appends the actor's surfaces at time t (seconds since the sequence start).
  virtual void surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const = 0;
  virtual bool movingAt(double t) const = 0;
  /// A sphere that encloses the actor at time t.
  virtual Sphere boundsAt(double t, const Ground& ground) const = 0;

  ActorKind kind() const { return kind_; }
  std::uint16_t instance() const { return instance_; }

 private:
  ActorKind kind_;
  std::uint16_t instance_;
};

struct PedestrianBody {
  double height = 1.75;
  double reflectivity = 0.3;
  double swing_amplitude = 0.42;  ///< leg swing at full stride, radians
};

class Pedestrian final : public Actor {
 public:
  Pedestrian(std::uint16_t instance, PathMotion path, PedestrianBody body);
  void surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const override;
  bool movingAt(double t) const override { return path_.movingAt(t); }
  Sphere boundsAt(double t, const Ground& ground) const override;
  const PathMotion& path() const { return path_; }

 private:
  PathMotion path_;
  PedestrianBody body_;
};

class Cyclist final : public Actor {
 public:
  Cyclist(std::uint16_t instance, PathMotion path, double reflectivity);
  void surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const override;
  bool movingAt(double t) const override { return path_.movingAt(t); }
  Sphere boundsAt(double t, const Ground& ground) const override;

 private:
  PathMotion path_;
  double reflectivity_;
};

class Car final : public Actor {
 public:
  Car(std::uint16_t instance, PathMotion path, double reflectivity);
  void surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const override;
  bool movingAt(double t) const override { return path_.movingAt(t); }
  Sphere boundsAt(double t, const Ground& ground) const override;

 private:
  PathMotion path_;
  double reflectivity_;
};

/// A sphere, cube or cylinder moving back and forth, horizontally or vertically.
class MovingShape final : public Actor {
 public:
  MovingShape(std::uint16_t instance, Shape shape_at_origin, PingPongMotion motion,
              double reflectivity);
  void surfacesAt(double t, const Ground& ground, std::vector<Surface>& out) const override;
  bool movingAt(double) const override { return motion_.speed > 0.0; }
  Sphere boundsAt(double t, const Ground& ground) const override;

 private:
  Shape shape_;
  PingPongMotion motion_;
  double reflectivity_;
  double radius_;
};

}  // namespace dynalabel::sim
