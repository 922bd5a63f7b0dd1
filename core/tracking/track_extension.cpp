// Following a track into the scans around it: registration of the object into the next scan,
// what stands apart from it, the old-surface test, and the parts of a validated object a track
// does not explain.
#include <algorithm>
#include <cmath>

#include "core/segmentation/range_image_clustering.hpp"
#include "core/tracking/tracker_internal.hpp"

namespace dynalabel::tracking {
using detail::kLocalScans;
using detail::kMaxStep_m;
using detail::medianVelocity;

std::vector<std::int32_t> Tracker::standingApart(std::uint32_t track, const Observation& from,
                                                 std::size_t from_at, const Slot& into,
                                                 const Eigen::Vector3f& lo,
                                                 const Eigen::Vector3f& hi, float near) {
  const float inverse_voxel = 1.0f / config_.voxel_size_m;
  Slot& from_slot = *slots_[from_at];
  std::vector<std::int32_t> apart = from_slot.apartFrom(from, lo, hi, near, inverse_voxel);
  // Of those, only what also stood there in the nearest scan held where the track was elsewhere
  // (its centroid two `near` away): the parts of a slow object that its observation missed lie
  // within its reach, not where it was scans before. A track too young or too slow for such a
  // scan keeps them all apart.
  const std::ptrdiff_t away = from_slot.view.scan > into.view.scan ? 1 : -1;
  const auto held = static_cast<std::ptrdiff_t>(slots_.size());
  for (std::ptrdiff_t k = static_cast<std::ptrdiff_t>(from_at) + away; k >= 0 && k < held;
       k += away) {
    Slot& then = *slots_[static_cast<std::size_t>(k)];
    const Observation* was = then.of(track);
    if (!was) break;
    if ((was->centroid - from.centroid).norm() < 2.0f * near) continue;
    const PointHash stood(*then.view.world, then.apartFrom(*was, lo, hi, near, inverse_voxel),
                          Eigen::Vector3f::Zero(), near);
    const auto& world = *from_slot.view.world;
    apart.erase(std::remove_if(apart.begin(), apart.end(),
                               [&](std::int32_t i) {
                                 return !stood.nearest(world[static_cast<std::size_t>(i)]);
                               }),
                apart.end());
    break;
  }
  return apart;
}

std::optional<Tracker::Observation> Tracker::extend(std::uint32_t track, const Observation& from,
                                                    std::size_t from_at,
                                                    const Eigen::Vector3f& shift,
                                                    bool known_velocity, const Reference& reference,
                                                    Slot& into) {
  const float voxel = config_.voxel_size_m;
  const ScanView& v = into.view;
  // Where to look: the expected box, widened by how far the object may be from where it is
  // expected (without a velocity yet it may have moved a metre or more: a car at 13 m/s).
  const float reach = known_velocity ? 2.0f * voxel : kMaxStep_m;
  const Eigen::Vector3f widen(reach, reach, voxel);
  const Eigen::Vector3f lo = from.lo + shift - widen, hi = from.hi + shift + widen;
  const float near = from.near(config_);
  // A track follows its own body only. What stands apart from it in the scan it comes from (a
  // person beside a slow walker, a parked car) is still there: it does not move with the track,
  // and a track that took it would carry it along as moving.
  const PointHash standing(*slots_[from_at]->view.world,
                           standingApart(track, from, from_at, into, lo, hi, near),
                           Eigen::Vector3f::Zero(), near);
  const auto standsApart = [&](std::int32_t i) {
    return standing.nearest((*v.world)[static_cast<std::size_t>(i)]).has_value();
  };
  into.buildIndex(1.0f / voxel);
  std::vector<std::int32_t> seeds = into.pointsIn(lo, hi, 1.0f / voxel);
  seeds.erase(std::remove_if(seeds.begin(), seeds.end(), standsApart), seeds.end());
  if (seeds.size() < static_cast<std::size_t>(config_.min_points)) return std::nullopt;
  const auto grown = segmentation::growClustersFromSeeds(
      *v.sensor, *v.range, *v.image, into.available, *v.no_growth, seeds,
      config_.segmentation_angle_deg, *v.ring, *v.column);
  std::vector<std::int32_t> candidates;
  for (std::size_t i = 0; i < grown.size(); ++i)
    if (grown[i] >= 0 && inBox((*v.world)[i], lo, hi) && !standsApart(static_cast<std::int32_t>(i)))
      candidates.push_back(static_cast<std::int32_t>(i));
  // Where the object went: the horizontal shift that lays most of its points onto what grew,
  // then a fine translation-only ICP.
  const Eigen::Vector3f moved =
      registerShift(*from.world, from.sample, *v.world, candidates, shift, reach, near,
                    static_cast<std::size_t>(config_.min_points));
  // The same object a tenth of a second later has about the same shape: what grew beyond that
  // distance from where its points went leaked into its surroundings (a kerb, the bench a
  // pedestrian walks past).
  const PointHash expected_points(*from.world, from.points, moved, near);
  std::vector<std::int32_t> points;
  for (const auto i : candidates)
    if (expected_points.nearest((*v.world)[static_cast<std::size_t>(i)])) points.push_back(i);
  if (points.size() < static_cast<std::size_t>(config_.min_points)) return std::nullopt;
  // Nor may it grow much: coming out from behind something it may double in a scan, and it
  // gains points as the square of its distance when it comes closer; beyond that, or beyond a
  // few times what was validated, or far larger than that, it has merged with its surroundings.
  Observation obs = observe(into, std::move(points), false);
  const float closer =
      reference.range > 0.0f && obs.range > 0.0f
          ? std::max(1.0f, reference.range * reference.range / (obs.range * obs.range))
          : 1.0f;
  const auto n = static_cast<float>(obs.points.size());
  if (n > 2.0f * static_cast<float>(from.points.size()) + 10.0f ||
      n > 3.0f * closer * static_cast<float>(reference.points) + 10.0f)
    return std::nullopt;
  if (obs.diagonal() > reference.diagonal + 2.0f * voxel) return std::nullopt;
  // A cluster without height is a stretch of surface, not a body: the line one beam ring draws
  // across a table or a roof slides along with the sensor and looks like a moving object.
  if (obs.hi.z() - obs.lo.z() < voxel) return std::nullopt;
  obs.on_old_surface = onOldSurface(obs, from, *v.world);
  obs.moved_by = moved;
  return obs;
}

bool Tracker::onOldSurface(const Observation& obs, const Observation& from,
                           const std::vector<Eigen::Vector3f>& world) const {
  const auto* before = obs.slot_occupied_before;
  if (!before) return false;
  // The object's own voxels of the scan before do not count: a slow object overlaps itself.
  const float inverse_voxel = 1.0f / config_.voxel_size_m;
  std::vector<std::uint64_t> own;
  for (const auto i : from.points)
    own.push_back(voxelKey((*from.world)[static_cast<std::size_t>(i)], inverse_voxel));
  std::sort(own.begin(), own.end());
  std::size_t old = 0;
  for (const auto i : obs.points) {
    const auto k = static_cast<std::size_t>(i);
    old += (*before)[k] &&
           !std::binary_search(own.begin(), own.end(), voxelKey(world[k], inverse_voxel));
  }
  return 2 * old > obs.points.size();
}

std::vector<std::int32_t> Tracker::unexplainedPart(const Observation& last,
                                                   const Eigen::Vector3f& shift,
                                                   const std::vector<std::int32_t>& points) const {
  const Slot& slot = *slots_.back();
  const float near = std::max(config_.voxel_size_m, last.range * config_.beam_spacing_rad);
  const PointHash moved(*last.world, last.points, shift, near);
  std::vector<std::int32_t> out;
  for (const auto i : points)
    if (!moved.nearest((*slot.view.world)[static_cast<std::size_t>(i)])) out.push_back(i);
  return out;
}

void Tracker::extendBackward(std::uint32_t track) {
  // From the newest slot back through the ones not yet final.
  for (std::size_t k = slots_.size() - 1; k-- > 0;) {
    Slot& into = *slots_[k];
    const Slot& from_slot = *slots_[k + 1];
    const Observation* from = from_slot.of(track);
    if (!from || into.of(track)) return;
    const double dt = into.view.time_s - from_slot.view.time_s;  // negative
    auto obs = extend(track, *from, k + 1, velocity(track, false) * static_cast<float>(dt),
                      tracks_[track].steps.size() >= 2, reference(track, false), into);
    if (!obs) return;
    record(track, into, std::move(*obs));
  }
}

}  // namespace dynalabel::tracking
