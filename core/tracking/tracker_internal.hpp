#pragma once
// What the tracker's files share and nobody else sees: an object's observation in one scan, one
// scan's slot in the window, and the motion helpers.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/voxel_key.hpp"
#include "core/tracking/object_registration.hpp"
#include "core/tracking/tracker.hpp"

namespace dynalabel::tracking {
namespace detail {

/// Scans either side over which a track's speed at a scan is measured.
inline constexpr std::int64_t kLocalScans = 2;
/// How far an object may move in one scan before the tracker knows its velocity (20 m/s).
inline constexpr float kMaxStep_m = 2.0f;

/// The median velocity over the steps of [first, last), component by component: one step that
/// jumps (two objects taken for one) does not make a standing object move, and a cluster that
/// flickers back and forth goes nowhere. `where` is what moves: the chained `position` or the
/// `centroid`.
inline Eigen::Vector3d medianVelocity(std::vector<TrackStep>::const_iterator first,
                                      std::vector<TrackStep>::const_iterator last,
                                      Eigen::Vector3f TrackStep::*where = &TrackStep::position) {
  std::vector<double> v[3];
  for (auto it = first; it + 1 < last; ++it) {
    const double dt = (it + 1)->time_s - it->time_s;
    if (dt <= 0.0) continue;
    const Eigen::Vector3d d = ((*(it + 1)).*where - (*it).*where).cast<double>() / dt;
    for (int k = 0; k < 3; ++k) v[k].push_back(d[k]);
  }
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (v[k].empty()) continue;
    std::nth_element(v[k].begin(), v[k].begin() + static_cast<std::ptrdiff_t>(v[k].size() / 2),
                     v[k].end());
    out[k] = v[k][v[k].size() / 2];
  }
  return out;
}

}  // namespace detail

struct Tracker::Observation {
  const std::vector<Eigen::Vector3f>* world = nullptr;
  std::vector<std::int32_t> points;
  std::vector<std::int32_t> sample;  ///< of the points, for registration and overlaps
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero(), lo, hi;
  float range = 0.0f;  ///< mean distance from the sensor
  const std::vector<std::uint8_t>* slot_occupied_before = nullptr;
  bool validated = false;
  bool on_old_surface = false;
  /// Where registration put it relative to the observation it was followed from (none for the
  /// first observation of a track).
  std::optional<Eigen::Vector3f> moved_by;
  float diagonal() const { return (hi - lo).norm(); }
  /// How near the same surface lies a scan later: within half a voxel of the previous points,
  /// or within the beam spacing where the object is far and sampled sparsely (registration's
  /// radius, and what counts as the object's own body).
  float near(const TrackerConfig& config) const {
    return std::max(0.5f * config.voxel_size_m, range * config.beam_spacing_rad);
  }
};

struct Tracker::Slot {
  ScanView view;
  std::vector<std::int32_t> owner;                                  ///< per point: track id or -1
  std::vector<std::uint8_t> available;                              ///< usable and not owned
  std::vector<std::pair<std::uint32_t, Observation>> observations;  ///< by track
  /// (voxel key, point) of the points an object may grow from, sorted; built on first use.
  std::vector<std::pair<std::uint64_t, std::int32_t>> index;
  bool indexed = false;
  std::vector<std::int32_t> validated_points;  ///< of view.validated, sorted

  const Observation* of(std::uint32_t track) const {
    for (const auto& [id, obs] : observations)
      if (id == track) return &obs;
    return nullptr;
  }
  /// Free points in the box [lo, hi] (index built first).
  std::vector<std::int32_t> pointsIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                                     float inverse_voxel) const {
    std::vector<std::int32_t> out = indexedIn(lo, hi, inverse_voxel);
    out.erase(
        std::remove_if(out.begin(), out.end(),
                       [&](std::int32_t i) { return !available[static_cast<std::size_t>(i)]; }),
        out.end());
    return out;
  }
  /// Points an object may grow from in the box [lo, hi], owned or not (index built first), by
  /// voxel columns of the index.
  std::vector<std::int32_t> indexedIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                                      float inverse_voxel) const {
    std::vector<std::int32_t> out;
    const Eigen::Vector3i a = voxelOf(lo, inverse_voxel), b = voxelOf(hi, inverse_voxel);
    const auto& world = *view.world;
    for (int x = a.x(); x <= b.x(); ++x)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int z = a.z(); z <= b.z(); ++z) {
          const std::uint64_t k = voxelKey(x, y, z);
          for (auto it = std::lower_bound(index.begin(), index.end(), std::make_pair(k, -1));
               it != index.end() && it->first == k; ++it) {
            const auto i = static_cast<std::size_t>(it->second);
            if (inBox(world[i], lo, hi)) out.push_back(it->second);
          }
        }
    return out;
  }
  /// Points in the box [lo, hi] an object may grow from that stand apart from `body`: farther
  /// than `near` from its points, and in no object the evidence validated (which moves, whatever
  /// track holds it).
  std::vector<std::int32_t> apartFrom(const Observation& body, const Eigen::Vector3f& lo,
                                      const Eigen::Vector3f& hi, float near, float inverse_voxel) {
    buildIndex(inverse_voxel);
    const PointHash own(*body.world, body.points, Eigen::Vector3f::Zero(), near);
    std::vector<std::int32_t> out = indexedIn(lo, hi, inverse_voxel);
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](std::int32_t i) {
                               return std::binary_search(validated_points.begin(),
                                                         validated_points.end(), i) ||
                                      own.nearest((*view.world)[static_cast<std::size_t>(i)]);
                             }),
              out.end());
    return out;
  }
  void buildIndex(float inverse_voxel) {
    if (indexed) return;
    indexed = true;
    const auto& world = *view.world;
    for (std::size_t i = 0; i < world.size(); ++i)
      if ((*view.usable)[i] && !(*view.no_growth)[i])
        index.push_back({voxelKey(world[i], inverse_voxel), static_cast<std::int32_t>(i)});
    std::sort(index.begin(), index.end());
  }
};

}  // namespace dynalabel::tracking
