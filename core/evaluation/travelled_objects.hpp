#pragma once
// Which ground-truth moving objects visibly move within a sequence. SemanticKITTI labels an
// object "moving" for its whole track, also in a one-second clip where it barely moves; no
// occupancy method can see motion below about a voxel. Scoring only the objects whose centroid
// travels at least a given distance in the world says how well the visible motion is found.
#include <cstdint>
#include <functional>
#include <optional>
#include <set>

#include "core/scan/labels.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::evaluation {

/// The ground truth of scan i (nullopt where a scan has none).
using TruthLookup = std::function<std::optional<Labels>(std::size_t)>;

/// Moving objects (class and instance, as a label with both) whose points' centroid in the
/// world frame gets at least `min_travel_m` away from where it was in the first scan with it.
std::set<Label> objectsThatTravel(const Sequence& sequence, const TruthLookup& truth,
                                  double min_travel_m);

}  // namespace dynalabel::evaluation
