#include "core/sim/lidar_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/random.hpp"

namespace dynalabel::sim {
namespace {

struct ActiveShape {
  Surface surface;
  std::int32_t actor = -1;
};

}  // namespace

LidarSimulator::LidarSimulator(const World& world, SensorModel sensor, LidarNoise noise,
                               std::uint64_t seed)
    : world_(world), sensor_(std::move(sensor)), noise_(noise), seed_(seed) {
  beams_.reserve(static_cast<std::size_t>(sensor_.rings) * sensor_.columns);
  for (int c = 0; c < sensor_.columns; ++c)
    for (int r = 0; r < sensor_.rings; ++r) beams_.push_back(sensor_.beamDirection(r, c));
}

SimulatedScan LidarSimulator::simulate(std::size_t index, double stamp_s) const {
  SimulatedScan out;
  Random rng(seed_, 0x5CA9 + index);
  const int rows = sensor_.rings, cols = sensor_.columns;
  out.scan.stamp_ns = static_cast<std::int64_t>(std::llround(stamp_s * 1e9));
  out.scan.pose = world_.sensor_path.poseAt(stamp_s);
  out.scan.reserve(static_cast<std::size_t>(rows) * cols);
  out.labels.reserve(static_cast<std::size_t>(rows) * cols);

  std::vector<ActiveShape> shapes;
  std::vector<Surface> parts;
  std::vector<Sphere> actor_bounds(world_.actors.size());
  std::vector<std::uint8_t> actor_moving(world_.actors.size());

  for (int c = 0; c < cols; ++c) {
    const double tau = sensor_.timeOfColumn(c);
    const double t = stamp_s + tau;
    const Pose pose = world_.sensor_path.poseAt(t);
    const Eigen::Vector3d origin = pose.translation();
    const Eigen::Matrix3d rotation = pose.linear();

    // Actors near enough to matter, posed at this column's time.
    shapes.clear();
    for (std::size_t a = 0; a < world_.actors.size(); ++a) {
      const Actor& actor = *world_.actors[a];
      const Sphere b = actor.boundsAt(t, world_.ground);
      if ((b.center - origin).norm() - b.radius > noise_.max_range_m) continue;
      actor_bounds[a] = b;
      actor_moving[a] = actor.movingAt(t) ? 1 : 0;
      parts.clear();
      actor.surfacesAt(t, world_.ground, parts);
      for (auto& p : parts) shapes.push_back({std::move(p), static_cast<std::int32_t>(a)});
    }

    const Eigen::Vector3d* column_beams = beams_.data() + static_cast<std::size_t>(c) * rows;
    for (int r = 0; r < rows; ++r) {
      const Ray ray{origin, rotation * column_beams[r]};
      double best_t = noise_.max_range_m;
      Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
      double rho = 0.0;
      std::int32_t actor = -1;
      bool hit = false;
      if (auto h = world_.ground.intersect(ray, best_t)) {
        best_t = h->t;
        normal = h->normal;
        rho = world_.ground.reflectivity;
        hit = true;
      }
      const SurfaceHit sh = world_.bvh.intersect(ray, best_t);
      if (sh.surface >= 0) {
        best_t = sh.hit.t;
        normal = sh.hit.normal;
        rho = world_.static_surfaces[static_cast<std::size_t>(sh.surface)].reflectivity;
        hit = true;
      }
      std::int32_t last_actor = -2;
      bool actor_in_reach = false;
      for (const ActiveShape& s : shapes) {
        if (s.actor != last_actor) {  // shapes of one actor are contiguous: one bounds test each
          last_actor = s.actor;
          const Sphere& b = actor_bounds[static_cast<std::size_t>(s.actor)];
          actor_in_reach = intersect(ray, b, -1e9, best_t).has_value() ||
                           (b.center - origin).squaredNorm() < b.radius * b.radius;
        }
        if (!actor_in_reach) continue;
        if (auto h = intersect(ray, s.surface.shape, 1e-6, best_t)) {
          best_t = h->t;
          normal = h->normal;
          rho = s.surface.reflectivity;
          actor = s.actor;
          hit = true;
        }
      }
      if (!hit) continue;
      // Returns fade with reflectivity and incidence; some vanish at random.
      const double cos_incidence = std::abs(normal.dot(ray.direction));
      const double reach =
          noise_.max_range_m * std::clamp(std::sqrt(rho * cos_incidence), 0.1, 1.0);
      if (best_t > reach || best_t < noise_.min_range_m || rng.chance(noise_.dropout)) continue;
      const double range = best_t + noise_.range_sigma_m * rng.normal();
      if (range < noise_.min_range_m) continue;
      const Eigen::Vector3d local = column_beams[r] * range;
      out.scan.xyz.push_back(local.cast<float>());
      const double intensity =
          1000.0 * rho * std::max(cos_incidence, 0.05) / (1.0 + (range / 25.0) * (range / 25.0));
      out.scan.intensity.push_back(
          static_cast<float>(std::max(0.0, intensity * (1.0 + 0.05 * rng.normal()))));
      out.scan.time.push_back(static_cast<float>(tau));
      out.scan.ring.push_back(static_cast<std::uint16_t>(r));
      out.scan.column.push_back(static_cast<std::uint16_t>(c));
      Label l = label::make(label::kStatic);
      if (actor >= 0) {
        const Actor& a = *world_.actors[static_cast<std::size_t>(actor)];
        const std::uint16_t cls =
            actor_moving[static_cast<std::size_t>(actor)]
                ? label::kMoving
                : (a.kind() == ActorKind::Pedestrian ? label::kPerson : label::kStatic);
        l = label::make(cls, a.instance());
      }
      out.labels.push_back(l);
    }
  }
  return out;
}

}  // namespace dynalabel::sim
