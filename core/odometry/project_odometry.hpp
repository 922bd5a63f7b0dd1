#pragma once
// Odometry with a project: labels from one of its label sets, and the resulting trajectory
// stored in it, named after the variant and the label set, with the run's summary.
#include <optional>

#include "core/odometry/odometry_run.hpp"
#include "core/store/project.hpp"

namespace dynalabel::odometry {

/// Labels of scan i in `set` (scans the set has no labels for give nullopt).
LabelLookup labelSetLookup(store::Project& project, std::int64_t set);

/// Stores the run's trajectory for `sequence_id`; returns the trajectory id.
std::int64_t storeOdometryRun(store::Project& project, std::int64_t sequence_id,
                              const OdometryRun& run,
                              const std::optional<store::LabelSetRecord>& labels_from);

/// "loam" or "loam-dynamic-aware" (the kinds stored with trajectories).
const char* trajectoryKind(bool dynamic_aware);

}  // namespace dynalabel::odometry
