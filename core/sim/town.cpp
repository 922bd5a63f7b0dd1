#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/sim/canopy.hpp"
#include "core/sim/random.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Distances kept from the person carrying the sensor, centre to centre (to the surface of a
/// moving shape): two body radii plus the half metre people leave when passing someone; a
/// cyclist keeps more. Checked once a scan, in which nobody closes more than a few decimetres.
constexpr double kCarrierClearance_m = 1.0;
constexpr double kCyclistCarrierClearance_m = 1.5;
constexpr double kCarrierCheckStep_s = 0.1;
constexpr double kHallHalfLength_m = 22.0, kHallHalfWidth_m = 13.0;
/// Walls beside the path (PopulationConfig::walls_beside_path): thickness, and how near the path
/// may come to one where it bends.
constexpr double kWallThickness_m = 0.3, kWallPathClearance_m = 0.6;

/// Axis-aligned footprints of the static obstacles, for keeping paths clear of them.
struct Footprints {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes;  // lo, hi

  void add(const Aabb& b) { boxes.push_back({b.lo.head<2>(), b.hi.head<2>()}); }
  bool blocked(const Eigen::Vector2d& p, double clearance) const {
    for (const auto& [lo, hi] : boxes)
      if (p.x() > lo.x() - clearance && p.x() < hi.x() + clearance && p.y() > lo.y() - clearance &&
          p.y() < hi.y() + clearance)
        return true;
    return false;
  }
  bool segmentBlocked(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const {
    const double len = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(len / 0.2));
    for (int k = 0; k <= steps; ++k)
      if (blocked(a + (b - a) * (static_cast<double>(k) / steps), clearance)) return true;
    return false;
  }
};

class TownBuilder {
 public:
  TownBuilder(const TownConfig& config, World& world)
      : config_(config), world_(world), rng_(config.seed, 0xC0FFEE) {}

  void build() {
    world_.ground.slope_x = rng_.uniform(-0.012, 0.012);
    world_.ground.slope_y = rng_.uniform(-0.012, 0.012);
    world_.ground.amplitude = rng_.uniform(0.02, 0.06);
    world_.ground.wavelength = rng_.uniform(18.0, 30.0);
    world_.ground.reflectivity = 0.22;

    GaitConfig gait;
    gait.height = rng_.uniform(1.6, 1.8);
    if (pop().sensor_height_m > 0.0) gait.height = pop().sensor_height_m;
    const bool hall = config_.scenario == Scenario::Hall;
    double rx = rng_.uniform(13.0, 17.0), ry = rng_.uniform(8.0, 11.0);
    const double wobble = rng_.uniform(0.5, 1.5);
    const double start = rng_.uniform(0.0, 2.0 * kPi);
    const bool clockwise = rng_.chance(0.5);
    if (hall) {
      // Indoors the loop keeps to the middle of the hall.
      rx *= kHallHalfLength_m / 29.0 * 1.3;
      ry *= kHallHalfWidth_m / 29.0 * 1.3;
      area_ = kHallHalfWidth_m - 1.0;
    }
    world_.sensor_path = SensorPath::loop(Eigen::Vector2d::Zero(), rx, ry, wobble, start, clockwise,
                                          gait, world_.ground);
    walkway_ = world_.sensor_path.samples(0.5);

    if (hall) {
      addHall();
    } else {
      addBuildings();
      addArcade();
      addStreetFurniture();
      addTrees();
      addParkedCars();
    }
    addWallsBesidePath();
    world_.buildBvh();
    addActors();
  }

 private:
  double groundAt(double x, double y) const { return world_.ground.height(x, y); }
  const PopulationConfig& pop() const { return config_.population; }

  /// A hall like a station concourse: walls, a ceiling, two rows of pillars, benches, kiosks.
  void addHall() {
    const double L = kHallHalfLength_m, W = kHallHalfWidth_m;
    const double height = rng_.uniform(4.5, 7.0);
    for (const double sx : {-1.0, 1.0}) {
      addBox(sx * (L + 0.2), 0.0, 0.4, 2.0 * W + 0.8, -0.5, height + 0.5, 0.0, 0.5);
      addBox(0.0, sx * (W + 0.2), 2.0 * L + 0.8, 0.4, -0.5, height + 0.5, 0.0, 0.5);
    }
    world_.static_surfaces.push_back(
        {Box{Eigen::Vector3d(0.0, 0.0, groundAt(0.0, 0.0) + height + 0.15),
             Eigen::Vector3d(L + 0.4, W + 0.4, 0.15), 0.0},
         0.35});
    const double row = rng_.uniform(0.45, 0.6) * W;
    for (double x = -L + 4.0; x < L - 2.0; x += rng_.uniform(6.0, 9.0))
      for (const double y : {-row, row}) addBox(x, y, 0.6, 0.6, -0.2, height + 0.3, 0.0, 0.5);
    for (int k = 0; k < 6; ++k) {
      const auto p = freeSpot(area_ - 1.0, 1.2, 2.0);
      if (!p) continue;
      if (k % 2 == 0) {
        addBox(p->x(), p->y(), 1.8, 0.45, 0.42, 0.05, 0.0, 0.4);  // a bench
      } else {
        addBox(p->x(), p->y(), rng_.uniform(1.5, 3.0), rng_.uniform(1.0, 2.0), -0.2,
               rng_.uniform(1.0, 2.4), 0.0, rng_.uniform(0.3, 0.6));  // a kiosk or stand
      }
    }
  }

  /// Walls parallel to the carrier's path, 0.7-1.5 m from it, that the path never comes within
  /// kWallPathClearance_m of where it bends. Drawn from their own stream, so a scene without
  /// them is the one it was.
  void addWallsBesidePath() {
    Random rng(config_.seed, 6000);
    const auto at = [&](double t) -> Eigen::Vector2d {
      return world_.sensor_path.poseAt(t).translation().head<2>();
    };
    for (int added = 0, tries = 0; added < pop().walls_beside_path && tries < 200; ++tries) {
      // Beside where the sequence walks, not elsewhere on the loop.
      const double t = rng.uniform(0.5, std::max(0.5, config_.duration_s - 0.5));
      const Eigen::Vector2d here = at(t);
      const Eigen::Vector2d along = (at(t + 0.5) - at(t - 0.5)).normalized();
      const Eigen::Vector2d across(-along.y(), along.x());
      const double side = rng.chance(0.5) ? 1.0 : -1.0;
      const double gap = rng.uniform(0.7, 1.5), length = rng.uniform(3.0, 8.0);
      const double height = rng.uniform(2.2, 3.5), rho = rng.uniform(0.3, 0.6);
      const Eigen::Vector2d centre = here + side * (gap + 0.5 * kWallThickness_m) * across;
      const double yaw = std::atan2(along.y(), along.x());
      bool clear = true;
      for (const auto& w : walkway_)
        clear = clear && distanceToWall(w, centre, yaw, length) >= kWallPathClearance_m;
      for (double u = -0.5 * length; clear && u <= 0.5 * length; u += 0.5)
        clear = !footprints_.blocked(centre + u * along, 0.3);
      if (!clear) continue;
      addBox(centre.x(), centre.y(), length, kWallThickness_m, -0.2, height, yaw, rho);
      ++added;
    }
  }

  /// Distance in the ground plane from `p` to a wall of kWallThickness_m centred at `centre`.
  static double distanceToWall(const Eigen::Vector2d& p, const Eigen::Vector2d& centre, double yaw,
                               double length) {
    const Eigen::Vector2d d = p - centre;
    const double u = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
    const double v = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
    return std::hypot(std::max(std::abs(u) - 0.5 * length, 0.0),
                      std::max(std::abs(v) - 0.5 * kWallThickness_m, 0.0));
  }

  bool nearWalkway(const Eigen::Vector2d& p, double clearance) const {
    for (const auto& w : walkway_)
      if ((w - p).squaredNorm() < clearance * clearance) return true;
    return false;
  }

  /// Whether something at `at(t)` comes within `clearance` of the person carrying the sensor
  /// during [t0, t1]: people, cyclists and moving shapes keep out of the carrier's way (nobody
  /// walks through the person with the sensor).
  template <typename PositionAt>
  bool meetsCarrier(double t0, double t1, double clearance, PositionAt at) const {
    for (double t = t0; t <= t1; t += kCarrierCheckStep_s) {
      const Eigen::Vector2d carrier = world_.sensor_path.poseAt(t).translation().head<2>();
      if ((at(t) - carrier).squaredNorm() < clearance * clearance) return true;
    }
    return false;
  }

  /// Adds a static box standing on the ground (z0 = its bottom above the terrain).
  void addBox(double x, double y, double sx, double sy, double z0, double sz, double yaw,
              double rho, bool obstacle = true) {
    Box b{Eigen::Vector3d(x, y, groundAt(x, y) + z0 + 0.5 * sz),
          Eigen::Vector3d(0.5 * sx, 0.5 * sy, 0.5 * sz), yaw};
    world_.static_surfaces.push_back({b, rho});
    if (obstacle && z0 < 2.0) footprints_.add(bounds(b));
  }

  void addCylinder(double x, double y, double r, double z0, double h, double rho) {
    Cylinder c{Eigen::Vector3d(x, y, groundAt(x, y) + z0 + 0.5 * h), Eigen::Vector3d::UnitZ(), r,
               0.5 * h};
    world_.static_surfaces.push_back({c, rho});
    if (z0 < 2.0) footprints_.add(bounds(c));
  }

  /// A spot at least `clearance` from the walkway and other obstacles, within `radius` of the
  /// centre; nullopt after too many tries.
  std::optional<Eigen::Vector2d> freeSpot(double radius, double clearance,
                                          double walkway_clearance) {
    for (int tries = 0; tries < 200; ++tries) {
      const Eigen::Vector2d p(rng_.uniform(-radius, radius), rng_.uniform(-radius, radius));
      if (!nearWalkway(p, walkway_clearance) && !footprints_.blocked(p, clearance)) return p;
    }
    return std::nullopt;
  }

  void addBuildings() {
    // A ring of building blocks around the square, with streets between them.
    const double inner = rng_.uniform(31.0, 35.0);
    for (int side = 0; side < 4; ++side) {
      double along = -inner - 6.0;
      while (along < inner + 6.0) {
        const double width = rng_.uniform(7.0, 16.0);
        const double depth = rng_.uniform(6.0, 10.0);
        const double height = rng_.uniform(6.0, 16.0);
        const double centre = along + 0.5 * width;
        const double offset = inner + 0.5 * depth;
        const double x = side < 2 ? centre : (side == 2 ? offset : -offset);
        const double y = side < 2 ? (side == 0 ? offset : -offset) : centre;
        const double sx = side < 2 ? width : depth, sy = side < 2 ? depth : width;
        addBox(x, y, sx, sy, -0.5, height + 0.5, 0.0, rng_.uniform(0.3, 0.7));
        along += width + (rng_.chance(0.3) ? rng_.uniform(4.0, 8.0) : 0.0);  // a street
      }
    }
    // A few walls and low walls inside the square.
    for (int k = 0; k < 4; ++k) {
      const auto p = freeSpot(26.0, 1.0, 3.0);
      if (!p) continue;
      const bool low = rng_.chance(0.5);
      const double len = rng_.uniform(3.0, 8.0);
      const bool along_x = rng_.chance(0.5);
      addBox(p->x(), p->y(), along_x ? len : 0.3, along_x ? 0.3 : len, -0.2,
             low ? rng_.uniform(0.6, 1.0) : rng_.uniform(2.2, 3.5), 0.0, rng_.uniform(0.3, 0.6));
    }
  }

  void addArcade() {
    // A roofed hall along one side of the square: pillars under a ceiling slab.
    const double side = rng_.chance(0.5) ? 1.0 : -1.0;
    const double y0 = side * rng_.uniform(20.0, 23.0);
    const double roof_h = rng_.uniform(4.0, 5.0);
    const double x_lo = -18.0, x_hi = 18.0;
    world_.static_surfaces.push_back(
        {Box{Eigen::Vector3d(0.0, y0 + side * 4.0, groundAt(0.0, y0) + roof_h + 0.2),
             Eigen::Vector3d(0.5 * (x_hi - x_lo), 5.0, 0.2), 0.0},
         0.35});
    const bool round = rng_.chance(0.5);
    for (double x = x_lo; x <= x_hi; x += rng_.uniform(4.0, 5.0)) {
      for (double dy : {0.0, 8.0}) {
        const double y = y0 + side * dy;
        if (round)
          addCylinder(x, y, 0.3, -0.2, roof_h + 0.3, 0.5);
        else
          addBox(x, y, 0.6, 0.6, -0.2, roof_h + 0.3, 0.0, 0.5);
      }
    }
  }

  void addStreetFurniture() {
    // Thin poles (lamps, signs, bollards): hard for the labeler, seen only in some scans.
    for (int k = 0; k < 16; ++k) {
      const auto p = freeSpot(28.0, 0.5, 1.2);
      if (!p) continue;
      if (rng_.chance(0.3))
        addCylinder(p->x(), p->y(), 0.09, -0.1, 1.0, 0.6);  // bollard
      else
        addCylinder(p->x(), p->y(), rng_.uniform(0.04, 0.08), -0.1, rng_.uniform(2.5, 4.5), 0.6);
    }
    // Benches: seat, backrest and legs.
    for (int k = 0; k < 8; ++k) {
      const auto p = freeSpot(26.0, 1.0, 2.0);
      if (!p) continue;
      const bool along_x = rng_.chance(0.5);
      const double L = 1.8;
      const double sx = along_x ? L : 0.45, sy = along_x ? 0.45 : L;
      addBox(p->x(), p->y(), sx, sy, 0.42, 0.05, 0.0, 0.4);
      const double bx = along_x ? 0.0 : 0.22, by = along_x ? 0.22 : 0.0;
      addBox(p->x() + bx, p->y() + by, along_x ? L : 0.05, along_x ? 0.05 : L, 0.5, 0.4, 0.0, 0.4);
      for (double e : {-0.8, 0.8})
        addBox(p->x() + (along_x ? e : 0.0), p->y() + (along_x ? 0.0 : e), 0.06, 0.4, 0.0, 0.42,
               0.0, 0.3);
    }
    // Shelves / market stalls: posts and boards with gaps between them.
    for (int k = 0; k < 6; ++k) {
      const auto p = freeSpot(26.0, 1.2, 2.5);
      if (!p) continue;
      const bool along_x = rng_.chance(0.5);
      const double w = rng_.uniform(1.5, 2.5), d = 0.6, h = rng_.uniform(1.5, 2.0);
      const double sx = along_x ? w : d, sy = along_x ? d : w;
      for (double ex : {-0.5, 0.5})
        for (double ey : {-0.5, 0.5})
          addBox(p->x() + ex * (sx - 0.05), p->y() + ey * (sy - 0.05), 0.05, 0.05, 0.0, h, 0.0,
                 0.4);
      for (double z = 0.3; z < h; z += rng_.uniform(0.4, 0.55))
        addBox(p->x(), p->y(), sx, sy, z, 0.03, 0.0, 0.45);
    }
  }

  void addTrees() {
    for (int k = 0; k < 10; ++k) {
      const auto p = freeSpot(28.0, 2.0, 3.0);
      if (!p) continue;
      const double trunk_h = rng_.uniform(2.2, 3.2);
      addCylinder(p->x(), p->y(), rng_.uniform(0.12, 0.22), -0.2, trunk_h + 0.5, 0.35);
      // A sparse canopy of small leaf clumps: rays pass between them in some scans only.
      const double R = rng_.uniform(1.6, 2.6);
      const Eigen::Vector3d c(p->x(), p->y(), groundAt(p->x(), p->y()) + trunk_h + 0.8 * R);
      const int clumps = rng_.uniform(50, 90);
      addLeafCanopy(world_.static_surfaces, rng_, c, R, clumps);
    }
  }

  void addParkedCars() {
    // Parked cars along the street in front of one side of buildings.
    street_y_ = -rng_.uniform(26.5, 28.0);
    for (double x = -24.0; x < 24.0; x += rng_.uniform(5.5, 9.0)) {
      if (rng_.chance(0.35)) continue;
      const double y = street_y_ - 3.2;
      addBox(x, y, 4.2, 1.8, 0.34, 0.76, 0.0, rng_.uniform(0.3, 0.8));
      addBox(x - 0.25, y, 2.3, 1.6, 1.1, 0.54, 0.0, 0.12);
    }
  }

  PathMotion walkingPath(Random& rng, double speed, double pause_probability, double clearance,
                         double carrier_clearance, Eigen::Vector2d start, double leg_min,
                         double leg_max) const {
    std::vector<PathMotion::Waypoint> waypoints{{start, 0.0}};
    double t = 0.0;
    Eigen::Vector2d here = start;
    while (t < config_.duration_s + 5.0) {
      Eigen::Vector2d next = here;
      bool found = false;
      const double pause = rng.chance(pause_probability) ? rng.uniform(1.0, 4.0) : 0.0;
      for (int tries = 0; tries < 60 && !found; ++tries) {
        const double a = rng.uniform(0.0, 2.0 * kPi);
        const double len = rng.uniform(leg_min, leg_max);
        next = here + len * Eigen::Vector2d(std::cos(a), std::sin(a));
        const double arrive = t + len / speed;
        found = inArea(next) && !footprints_.segmentBlocked(here, next, clearance) &&
                !meetsCarrier(t, arrive + pause, carrier_clearance, [&](double u) {
                  return u < arrive
                             ? Eigen::Vector2d(here + (next - here) * ((u - t) * speed / len))
                             : next;
                });
      }
      if (!found) next = here;
      t += (next - here).norm() / speed + pause + (found ? 0.0 : 1.0);
      waypoints.push_back({next, pause});
      here = next;
    }
    return PathMotion(std::move(waypoints), speed);
  }

  std::uint16_t nextInstance() { return next_instance_++; }

  /// A free spot for someone to start walking from, not where the carrier stands at the start.
  std::optional<Eigen::Vector2d> startSpot(double radius, double clearance,
                                           double carrier_clearance) {
    for (int tries = 0; tries < 20; ++tries) {
      const auto p = freeSpot(radius, clearance, 0.0);
      if (!p || !meetsCarrier(0.0, 0.0, carrier_clearance, [&](double) { return *p; })) return p;
    }
    return std::nullopt;
  }

  void addPedestrians(int walkers, int standing, double pause_probability, double group_fraction) {
    for (int k = 0; k < walkers;) {
      Random rng(config_.seed, 1000 + next_instance_);
      const auto start = startSpot(area_ - 2.0, 0.6, kCarrierClearance_m);
      if (!start) break;
      const double speed = rng.uniform(pop().walker_speed_min_mps, pop().walker_speed_max_mps);
      PathMotion leader =
          walkingPath(rng, speed, pause_probability, 0.5, kCarrierClearance_m, *start, 3.0, 14.0);
      // Some stand a while before they walk off (their own random stream: the defaults keep
      // every other draw as it was).
      Random starter(config_.seed, 7000 + next_instance_);
      if (pop().starter_fraction > 0.0 && starter.chance(pop().starter_fraction)) {
        PathMotion later = leader.startingAfter(starter.uniform(1.0, 4.0));
        if (!meetsCarrier(0.0, config_.duration_s, kCarrierClearance_m,
                          [&](double u) { return later.positionAt(u); }))
          leader = std::move(later);
      }
      const int group = rng.chance(group_fraction) ? rng.uniform(2, 3) : 1;
      for (int m = 0; m < group && k < walkers; ++m, ++k) {
        PedestrianBody body{rng.uniform(pop().person_height_min_m, pop().person_height_max_m),
                            rng.uniform(0.15, 0.6), rng.uniform(0.35, 0.5)};
        if (m == 0) {
          world_.actors.push_back(std::make_unique<Pedestrian>(nextInstance(), leader, body));
          continue;
        }
        // Group members walk beside the leader, offset sideways (same waypoints, shifted).
        std::vector<PathMotion::Waypoint> shifted;
        const double offset = (m % 2 ? 1.0 : -1.0) * rng.uniform(0.6, 0.8) * ((m + 1) / 2);
        for (double s = 0.0; s < config_.duration_s + 5.0; s += 0.5) {
          const Eigen::Vector2d p = leader.positionAt(s);
          const double h = leader.headingAt(s);
          shifted.push_back({p + offset * Eigen::Vector2d(-std::sin(h), std::cos(h)), 0.0});
        }
        // Walk the shifted polyline at the leader's pace: re-time it so it takes 0.5 s a sample.
        std::vector<PathMotion::Waypoint> timed;
        for (std::size_t j = 0; j < shifted.size(); ++j) {
          if (!timed.empty()) {
            const double len = (shifted[j].position - timed.back().position).norm();
            const double wait = std::max(0.0, 0.5 - len / speed);
            timed.back().pause_s += wait;
          }
          timed.push_back(shifted[j]);
        }
        PathMotion beside(timed, speed);
        if (meetsCarrier(0.0, config_.duration_s, kCarrierClearance_m,
                         [&](double u) { return beside.positionAt(u); })) {
          --k;  // this member would walk into the carrier: another leader walks in its place
          continue;
        }
        world_.actors.push_back(
            std::make_unique<Pedestrian>(nextInstance(), std::move(beside), body));
      }
    }
    for (int k = 0; k < standing; ++k) {
      Random rng(config_.seed, 5000 + next_instance_);
      const auto p = freeSpot(area_ - 3.0, 0.6, 1.5);
      if (!p) break;
      PedestrianBody body{rng.uniform(pop().person_height_min_m, pop().person_height_max_m),
                          rng.uniform(0.15, 0.6), 0.0};
      const double heading = rng.uniform(0.0, 2.0 * kPi);
      const Eigen::Vector2d q = *p + 0.01 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      world_.actors.push_back(std::make_unique<Pedestrian>(
          nextInstance(), PathMotion({{*p, config_.duration_s + 10.0}, {q, 0.0}}, 0.01), body));
    }
  }

  void addCyclists(int count) {
    for (int k = 0; k < count; ++k) {
      Random rng(config_.seed, 2000 + next_instance_);
      const auto start = startSpot(area_ - 5.0, 1.0, kCyclistCarrierClearance_m);
      if (!start) break;
      const PathMotion path = walkingPath(rng, rng.uniform(3.0, 5.5), 0.0, 1.0,
                                          kCyclistCarrierClearance_m, *start, 12.0, 30.0);
      world_.actors.push_back(
          std::make_unique<Cyclist>(nextInstance(), path, rng.uniform(0.2, 0.6)));
    }
  }

  void addCars(int count) {
    for (int k = 0; k < count; ++k) {
      Random rng(config_.seed, 3000 + next_instance_);
      const double y = street_y_ + (k % 2 ? 1.6 : -1.6);
      const double speed = rng.uniform(4.0, 8.0);
      std::vector<PathMotion::Waypoint> waypoints;
      const double x0 = rng.uniform(-30.0, 30.0);
      const bool east = rng.chance(0.5);
      waypoints.push_back({Eigen::Vector2d(x0, y), 0.0});
      // Drive to the end of the street, turn, come back: as often as the sequence needs.
      double t = 0.0, x = x0;
      bool dir = east;
      while (t < config_.duration_s + 5.0) {
        const double target = dir ? 40.0 : -40.0;
        t += std::abs(target - x) / speed + 2.0;
        x = target;
        waypoints.push_back({Eigen::Vector2d(x, y), rng.uniform(0.0, 2.0)});
        dir = !dir;
      }
      world_.actors.push_back(std::make_unique<Car>(nextInstance(), PathMotion(waypoints, speed),
                                                    rng.uniform(0.3, 0.8)));
    }
  }

  void addMovingShapes(int count) {
    for (int k = 0, attempts = 0; k < count && attempts < 20 * count; ++attempts) {
      Random rng(config_.seed, 4000 + next_instance_);
      const auto p = freeSpot(area_ - 5.0, 1.5, 1.0);
      if (!p) break;
      const double size = rng.uniform(0.35, 1.3);
      Shape shape;
      switch (rng.uniformInt(0, 2)) {
        case 0:
          shape = Sphere{Eigen::Vector3d::Zero(), 0.5 * size};
          break;
        case 1:
          shape = Box{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.5 * size),
                      rng.uniform(0.0, kPi)};
          break;
        default:
          shape =
              Cylinder{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.4 * size, 0.5 * size};
          break;
      }
      PingPongMotion motion;
      motion.speed = rng.uniform(0.3, 2.5);
      motion.phase_s = rng.uniform(0.0, 10.0);
      const double lift = 0.5 * size + rng.uniform(0.0, 1.5);
      motion.a = Eigen::Vector3d(p->x(), p->y(), lift);
      if (rng.chance(0.4)) {  // vertical, travelling at least twice its own size
        motion.b =
            motion.a + Eigen::Vector3d(0.0, 0.0, rng.uniform(std::max(1.5, 2.0 * size), 3.5));
      } else {
        Eigen::Vector2d q = *p;
        for (int tries = 0; tries < 30; ++tries) {
          const double a = rng.uniform(0.0, 2.0 * kPi);
          q = *p + rng.uniform(std::max(4.0, 4.0 * size), 12.0) *
                       Eigen::Vector2d(std::cos(a), std::sin(a));
          if (!footprints_.segmentBlocked(*p, q, 0.6 * size + 0.3)) break;
          q = *p;
        }
        motion.b = Eigen::Vector3d(q.x(), q.y(), lift);
      }
      const double reach = 0.5 * size + kCarrierClearance_m;
      if (meetsCarrier(0.0, config_.duration_s, reach,
                       [&](double u) { return Eigen::Vector2d(motion.positionAt(u).head<2>()); }))
        continue;  // it would sweep through the carrier
      world_.actors.push_back(
          std::make_unique<MovingShape>(nextInstance(), shape, motion, rng.uniform(0.2, 0.8)));
      ++k;
    }
  }

  void addActors() {
    switch (config_.scenario) {
      case Scenario::Crowd:
        addPedestrians(42, 4, 0.12, 0.35);
        addMovingShapes(2);
        break;
      case Scenario::Mixed:
        addPedestrians(14, 2, 0.12, 0.3);
        addCyclists(4);
        addCars(2);
        addMovingShapes(10);
        break;
      case Scenario::Static:
        addPedestrians(0, 6, 0.0, 0.0);  // people standing still are part of the static world
        break;
      case Scenario::Hall:
        addPedestrians(34, 3, 0.1, 0.5);
        break;
      case Scenario::Drive:
        break;  // built by buildAvenue
    }
  }

  const TownConfig& config_;
  World& world_;
  Random rng_;
  Footprints footprints_;
  std::vector<Eigen::Vector2d> walkway_;
  double street_y_ = -27.0;
  double area_ = 29.0;  ///< people walk within this distance of the centre (per axis in a hall)
  bool inArea(const Eigen::Vector2d& p) const {
    return config_.scenario == Scenario::Hall
               ? std::abs(p.x()) < kHallHalfLength_m - 1.0 && std::abs(p.y()) < area_
               : p.norm() < area_;
  }
  std::uint16_t next_instance_ = 1;
};

}  // namespace

Scenario parseScenario(const std::string& name) {
  if (name == "crowd") return Scenario::Crowd;
  if (name == "mixed") return Scenario::Mixed;
  if (name == "static") return Scenario::Static;
  if (name == "hall") return Scenario::Hall;
  if (name == "drive") return Scenario::Drive;
  fail("unknown scenario '" + name + "' (expected crowd, mixed, static, hall or drive)");
}

std::string toString(Scenario scenario) {
  switch (scenario) {
    case Scenario::Crowd:
      return "crowd";
    case Scenario::Mixed:
      return "mixed";
    case Scenario::Static:
      return "static";
    case Scenario::Hall:
      return "hall";
    case Scenario::Drive:
      return "drive";
  }
  return "crowd";
}

std::unique_ptr<World> buildTown(const TownConfig& config) {
  if (config.scenario == Scenario::Drive) return buildAvenue(config);
  auto world = std::make_unique<World>();
  TownBuilder(config, *world).build();
  return world;
}

}  // namespace dynalabel::sim
