#pragma once
// Fixing an object across scans with the labeller's tracks (the GUI's track panel and "apply
// along the track"): the tracks a label set was made with, the tracks present in a scan, and
// the points of one track in every scan it was followed in — what an edit along it would
// change, shown before it is applied.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/scan/labels.hpp"
#include "core/store/project.hpp"
#include "core/tracking/tracker.hpp"

namespace dynalabel::pipeline {

/// The set whose tracks the labels of `set` come from: itself or the nearest ancestor with
/// stored tracks (a manual copy of an automatic set); nullopt when none has any.
std::optional<std::int64_t> trackSource(store::Project& project, std::int64_t set);

/// The tracks stored with `set` (its own, not an ancestor's); empty when there are none.
std::vector<tracking::Track> loadTracks(store::Project& project, std::int64_t set);

/// The track most of `points` (of scan `scan`) belong to in `tracks_set`; nullopt when none of
/// them is on a track.
std::optional<std::uint32_t> trackOfPoints(store::Project& project, std::int64_t tracks_set,
                                           std::size_t scan,
                                           const std::vector<std::uint32_t>& points);

/// The points of `track` in every scan of `steps_scans` (the scans its track steps cover, from
/// where it appears until it leaves), as edits to `label`, skipping points already labelled so
/// in `labels_set`. Scans where nothing would change are left out.
std::vector<store::ScanEdit> editAlongTrack(store::Project& project, std::int64_t tracks_set,
                                            std::int64_t labels_set, std::uint32_t track,
                                            const std::vector<std::size_t>& steps_scans,
                                            Label label);

}  // namespace dynalabel::pipeline
