#include "core/tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>

#include "core/common/error.hpp"
#include "core/segmentation/range_image_clustering.hpp"
#include "core/tracking/tracker_internal.hpp"

namespace dynalabel::tracking {
using detail::kLocalScans;
using detail::kMaxStep_m;
using detail::medianVelocity;
Tracker::Tracker(TrackerConfig config) : config_(config) {
  if (config_.window_scans < 1 || config_.motion_window_scans < 0 ||
      config_.motion_window_scans > config_.window_scans)
    fail("tracker: need 1 <= window and 0 <= motion window <= window");
}

Tracker::~Tracker() = default;

Tracker::Observation Tracker::observe(const Slot& slot, std::vector<std::int32_t> points,
                                      bool validated) const {
  Observation o;
  o.world = slot.view.world;
  o.slot_occupied_before = slot.view.occupied_before;
  o.validated = validated;
  o.lo = Eigen::Vector3f::Constant(1e30f);
  o.hi = Eigen::Vector3f::Constant(-1e30f);
  for (const auto i : points) {
    const Eigen::Vector3f& p = (*o.world)[static_cast<std::size_t>(i)];
    o.range += (*slot.view.range)[static_cast<std::size_t>(i)];
    o.centroid += p;
    o.lo = o.lo.cwiseMin(p);
    o.hi = o.hi.cwiseMax(p);
  }
  if (!points.empty()) {
    o.centroid /= static_cast<float>(points.size());
    o.range /= static_cast<float>(points.size());
  }
  o.points = std::move(points);
  o.sample = sampleByPosition(*o.world, o.points, kSamplePoints);
  return o;
}

void Tracker::record(std::uint32_t track, Slot& slot, Observation obs, bool own) {
  if (own)
    for (const auto i : obs.points) {
      slot.owner[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(track);
      slot.available[static_cast<std::size_t>(i)] = 0;
    }
  Track& t = tracks_[track];
  TrackStep step;
  step.scan = slot.view.scan;
  step.time_s = slot.view.time_s;
  step.centroid = obs.centroid;
  step.points = obs.points.size();
  step.diagonal = obs.diagonal();
  step.range = obs.range;
  step.on_old_surface = obs.on_old_surface;
  step.validated = step.moving = obs.validated;
  const bool forward = t.steps.empty() || t.steps.back().scan < step.scan;
  // The track's path chains the registered moves: unlike the centroid, it does not wander as
  // different parts of an object come into view.
  step.position = obs.centroid;
  if (!t.steps.empty() && obs.moved_by)
    step.position = (forward ? t.steps.back() : t.steps.front()).position + *obs.moved_by;
  if (forward)
    t.steps.push_back(step);
  else
    t.steps.insert(t.steps.begin(), step);
  t.validated_scans += obs.validated ? 1 : 0;
  slot.observations.emplace_back(track, std::move(obs));
}

Eigen::Vector3f Tracker::velocity(std::uint32_t track, bool at_end) const {
  const auto& steps = tracks_[track].steps;
  if (steps.size() < 2) return Eigen::Vector3f::Zero();
  const std::size_t span = std::min<std::size_t>(3, steps.size() - 1);
  const TrackStep& a = at_end ? steps[steps.size() - 1 - span] : steps[0];
  const TrackStep& b = at_end ? steps.back() : steps[span];
  const double dt = b.time_s - a.time_s;
  if (dt <= 0.0) return Eigen::Vector3f::Zero();
  return (b.position - a.position) / static_cast<float>(dt);
}

Tracker::Reference Tracker::reference(std::uint32_t track, bool at_end) const {
  const auto& steps = tracks_[track].steps;
  Reference r;
  const auto take = [&](const TrackStep& s) {
    r.points = s.points;
    r.diagonal = s.diagonal;
    r.range = s.range;
  };
  if (at_end) {
    for (auto it = steps.rbegin(); it != steps.rend(); ++it)
      if (it->validated) return take(*it), r;
  } else {
    for (const auto& s : steps)
      if (s.validated) return take(s), r;
  }
  return r;
}

void Tracker::associate(Slot& slot) {
  const std::size_t t = slot.view.scan;
  const float voxel = config_.voxel_size_m;
  // The held slot before this one, where it is the scan before.
  const std::size_t previous_at = slots_.size() >= 2 ? slots_.size() - 2 : 0;
  Slot* previous = slots_.size() >= 2 ? slots_[previous_at].get() : nullptr;
  if (previous && previous->view.scan + 1 != t) previous = nullptr;
  const double dt = previous ? slot.view.time_s - previous->view.time_s : 0.0;
  // Each validated object against each track seen in the previous scan: the track's points,
  // moved at its velocity (or aligned when it has none yet) onto the object, must cover a
  // third of the smaller of the two. The pairs that cover the most points go together first.
  struct Match {
    std::size_t covered;        ///< track points near the object
    std::size_t object_inside;  ///< object points near the moved track
    std::size_t object;
    std::uint32_t track;
    Eigen::Vector3f shift;
  };
  std::vector<Match> matches;
  const auto& world = *slot.view.world;
  std::vector<Observation> objects;
  for (const auto& points : slot.view.validated) objects.push_back(observe(slot, points, true));
  std::sort(objects.begin(), objects.end(), [](const Observation& a, const Observation& b) {
    return lexicographic(a.centroid, b.centroid);
  });
  if (previous) {
    for (const auto& [id, obs] : previous->observations) {
      const bool known = tracks_[id].steps.size() >= 2;
      const Eigen::Vector3f predicted = velocity(id, true) * static_cast<float>(dt);
      const float gate = known ? 2.0f * voxel : kMaxStep_m;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        const Observation& object = objects[o];
        if (((obs.lo + predicted).array() - gate > object.hi.array()).any() ||
            ((obs.hi + predicted).array() + gate < object.lo.array()).any())
          continue;
        const Eigen::Vector3f shift =
            registerShift(*obs.world, obs.sample, world, object.points, predicted,
                          known ? 2.0f * voxel : kMaxStep_m, obs.near(config_), 1);
        // Counted on a few hundred points of each, scaled to all of them.
        const PointHash target(world, object.points, Eigen::Vector3f::Zero(), voxel);
        const PointHash moved(*obs.world, obs.points, shift, voxel);
        const auto& track_sample = obs.sample;
        const auto& object_sample = object.sample;
        Match m{0, 0, o, id, shift};
        for (const auto i : track_sample)
          m.covered += target.nearest((*obs.world)[static_cast<std::size_t>(i)] + shift) ? 1 : 0;
        for (const auto i : object_sample)
          m.object_inside += moved.nearest(world[static_cast<std::size_t>(i)]) ? 1 : 0;
        m.covered = m.covered * obs.points.size() / std::max<std::size_t>(1, track_sample.size());
        m.object_inside =
            m.object_inside * object.points.size() / std::max<std::size_t>(1, object_sample.size());
        if (10 * m.covered >= 3 * std::min(obs.points.size(), object.points.size()))
          matches.push_back(m);
      }
    }
  }
  std::sort(matches.begin(), matches.end(), [](const Match& a, const Match& b) {
    return std::tie(b.covered, a.object, a.track) < std::tie(a.covered, b.object, b.track);
  });
  // One object per track; an object split in two (a walker's legs apart from the body) joins
  // the track whose moved points hold most of it.
  std::vector<std::int64_t> object_track(objects.size(), -1);
  std::vector<std::pair<std::uint32_t, std::vector<std::int32_t>>> new_parts;
  std::vector<std::uint32_t> tracks_taken;
  std::vector<Eigen::Vector3f> shift_of_track;  // parallel to tracks_taken
  for (const auto& m : matches) {
    if (object_track[m.object] >= 0 ||
        std::find(tracks_taken.begin(), tracks_taken.end(), m.track) != tracks_taken.end())
      continue;
    object_track[m.object] = m.track;
    tracks_taken.push_back(m.track);
    shift_of_track.push_back(m.shift);
  }
  for (const auto& m : matches)
    if (object_track[m.object] < 0 && 2 * m.object_inside > objects[m.object].points.size() &&
        std::find(tracks_taken.begin(), tracks_taken.end(), m.track) != tracks_taken.end())
      object_track[m.object] = m.track;
  for (std::size_t k = 0; k < tracks_taken.size(); ++k) {
    const std::uint32_t track = tracks_taken[k];
    std::vector<std::int32_t> points;
    for (std::size_t o = 0; o < objects.size(); ++o)
      if (object_track[o] == static_cast<std::int64_t>(track))
        points.insert(points.end(), objects[o].points.begin(), objects[o].points.end());
    // Validated in part only (the rest of a walker failed the candidate ratio this scan): the
    // track is followed into the scan as well and keeps what it finds; what it adds is moving
    // only where the track's own motion says so, as in any scan the evidence missed.
    const Observation* last = previous->of(track);
    bool partly = false;
    if (last && 2 * points.size() < last->points.size()) {
      if (auto more =
              extend(track, *last, previous_at, velocity(track, true) * static_cast<float>(dt),
                     tracks_[track].steps.size() >= 2, reference(track, true), slot)) {
        points.insert(points.end(), more->points.begin(), more->points.end());
        partly = true;
      }
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    // A part the track's last points do not explain (a group member walking beside the one
    // tracked so far, validated for the first time) is looked for in the scans before, too.
    if (last) {
      std::vector<std::int32_t> unexplained = unexplainedPart(*last, shift_of_track[k], points);
      if (unexplained.size() >=
          std::max<std::size_t>(2 * static_cast<std::size_t>(config_.min_points),
                                points.size() / 4))
        new_parts.emplace_back(track, std::move(unexplained));
    }
    Observation obs = observe(slot, std::move(points), !partly);
    obs.moved_by = shift_of_track[k];
    record(track, slot, std::move(obs));
    if (partly) ++tracks_[track].validated_scans;  // the evidence saw part of it
  }
  std::vector<std::uint32_t> born;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    if (object_track[o] >= 0) continue;
    const auto id = static_cast<std::uint32_t>(tracks_.size());
    tracks_.push_back(Track{id, {}, 0});
    record(id, slot, std::move(objects[o]));
    born.push_back(id);
  }
  // Tracks the evidence missed in this scan are followed into it.
  if (previous) {
    for (const auto& [id, last] : previous->observations) {
      if (std::find(tracks_taken.begin(), tracks_taken.end(), id) != tracks_taken.end()) continue;
      if (auto obs = extend(id, last, previous_at, velocity(id, true) * static_cast<float>(dt),
                            tracks_[id].steps.size() >= 2, reference(id, true), slot))
        record(id, slot, std::move(*obs));
    }
  }
  for (const auto id : born) extendBackward(id);
  // Each such part begins a track of its own, back through the scans held; in this scan its
  // points stay with the track they were validated with, whose evidence it shares.
  for (auto& [track, part] : new_parts) {
    const auto id = static_cast<std::uint32_t>(tracks_.size());
    tracks_.push_back(Track{id, {}, 0});
    record(id, slot, observe(slot, std::move(part), true), false);
    tracks_[id].validated_scans = tracks_[track].validated_scans;
    extendBackward(id);
  }
}

void Tracker::add(ScanView scan) {
  if (finished_) fail("tracker: add after finish");
  if (!slots_.empty() && scan.scan != slots_.back()->view.scan + 1)
    fail("tracker: scans must come in order");
  auto slot = std::make_unique<Slot>();
  const std::size_t n = scan.world->size();
  slot->owner.assign(n, -1);
  slot->available.assign(scan.usable->begin(), scan.usable->end());
  slot->view = std::move(scan);
  for (const auto& object : slot->view.validated)
    slot->validated_points.insert(slot->validated_points.end(), object.begin(), object.end());
  std::sort(slot->validated_points.begin(), slot->validated_points.end());
  slots_.push_back(std::move(slot));
  associate(*slots_.back());
}

namespace {
using StepIt = std::vector<TrackStep>::const_iterator;

/// The steps of `t` from `reach` scans before scan `s` to `reach` after it (fewer at its ends;
/// steps are consecutive scans, so a window is a range of them).
std::pair<StepIt, StepIt> stepsAround(const Track& t, std::int64_t s, std::int64_t reach) {
  const auto first_scan = static_cast<std::int64_t>(t.steps.front().scan);
  const auto last_scan = static_cast<std::int64_t>(t.steps.back().scan);
  const auto index = [&](std::int64_t scan) {
    return static_cast<std::ptrdiff_t>(std::clamp(scan, first_scan, last_scan) - first_scan);
  };
  return {t.steps.cbegin() + index(s - reach), t.steps.cbegin() + index(s + reach) + 1};
}

/// The window's length in time, `2 w` times the mean step of [a, b): a track cut short by the
/// sequence's ends or its own start is measured over the same time as one seen throughout.
double windowSeconds(StepIt a, StepIt b, std::int64_t w) {
  return static_cast<double>(2 * w) * ((b - 1)->time_s - a->time_s) /
         std::max<double>(1.0, static_cast<double>(b - 1 - a));
}
}  // namespace

bool Tracker::movesWhereFollowed(const Track& t, const TrackStep& step) const {
  const auto s = static_cast<std::int64_t>(step.scan);
  const std::int64_t w = config_.motion_window_scans;
  const auto [a, b] = stepsAround(t, s, w);
  // Moving over the window, and still moving at this scan: a walker who stops is at rest
  // within a few scans, not only once the window has passed.
  const auto [la, lb] = stepsAround(t, s, kLocalScans);
  const double window_s = windowSeconds(a, b, w);
  const double travelled = medianVelocity(a, b).norm() * window_s;
  const double travelled_now = medianVelocity(la, lb).norm() * window_s;
  return !step.on_old_surface && b - a >= 3 && travelled >= config_.min_displacement_m &&
         travelled_now >= config_.min_displacement_m;
}

bool Tracker::atRest(const Track& t, const TrackStep& step) const {
  const auto s = static_cast<std::int64_t>(step.scan);
  const std::int64_t w = config_.motion_window_scans;
  const auto [a, b] = stepsAround(t, s, w);
  if (b - a <= w) return false;  // seen over less than half the window: says nothing about rest
  // Still over the window and at this scan, as movesWhereFollowed measures motion, but by the
  // centroids: registration of a standing body creeps by a few centimetres a scan. A median, not
  // the centroids' spread: two people who stand side by side split and merge, and the track's
  // centroid jumps between them, or between a head and a body, in single steps.
  const auto [la, lb] = stepsAround(t, s, kLocalScans);
  const double window_s = windowSeconds(a, b, w);
  const auto still = [&](StepIt first, StepIt last) {
    return medianVelocity(first, last, &TrackStep::centroid).norm() * window_s <
           config_.min_displacement_m;
  };
  return still(a, b) && still(la, lb);
}

void Tracker::settle(Slot& slot) {
  for (auto& [id, obs] : slot.observations) {
    Track& t = tracks_[id];
    auto step = std::find_if(t.steps.begin(), t.steps.end(),
                             [&](const TrackStep& x) { return x.scan == slot.view.scan; });
    if (step == t.steps.end()) continue;
    if (!obs.validated && t.validated_scans >= config_.min_validated_scans) {
      step->moving = movesWhereFollowed(t, *step);
    } else if (obs.validated && config_.rest_overrides_validation) {
      step->at_rest = atRest(t, *step);
      step->moving = !step->at_rest;
    }
  }
}

std::optional<TrackedScan> Tracker::takeFinal() {
  if (slots_.empty()) return std::nullopt;
  if (!finished_ && slots_.size() <= static_cast<std::size_t>(config_.window_scans))
    return std::nullopt;
  Slot& slot = *slots_.front();
  settle(slot);
  TrackedScan out;
  out.scan = slot.view.scan;
  const std::size_t n = slot.owner.size();
  out.track = slot.owner;
  out.moving.assign(n, 0);
  out.added.assign(n, 0);
  out.at_rest.assign(n, 0);
  for (const auto& [id, obs] : slot.observations) {
    const auto& steps = tracks_[id].steps;
    const auto step = std::find_if(steps.begin(), steps.end(),
                                   [&](const TrackStep& x) { return x.scan == out.scan; });
    const bool moving = step != steps.end() && step->moving;
    const bool at_rest = step != steps.end() && step->at_rest;
    for (const auto i : obs.points) {
      if (slot.owner[static_cast<std::size_t>(i)] != static_cast<std::int32_t>(id)) continue;
      out.moving[static_cast<std::size_t>(i)] = moving ? 1 : 0;
      out.added[static_cast<std::size_t>(i)] = obs.validated ? 0 : 1;
      out.at_rest[static_cast<std::size_t>(i)] = at_rest ? 1 : 0;
    }
  }
  slots_.pop_front();
  return out;
}

void Tracker::finish() {
  finished_ = true;
}

}  // namespace dynalabel::tracking
