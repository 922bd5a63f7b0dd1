#pragma once
// Odometry with a project: labels from one of its label sets, and each trajectory stored in it,
// named after the variant and the label set, with the run's summary.
#include <optional>
#include <vector>

#include "core/odometry/odometry_run.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {

/// Labels of scan i in `set` (scans the set has no labels for give nullopt).
odometry::LabelLookup labelSetLookup(store::Project& project, std::int64_t set);

/// Stores the run's trajectory for `sequence_id`; returns the trajectory id.
std::int64_t storeOdometryRun(store::Project& project, std::int64_t sequence_id,
                              const odometry::OdometryRun& run,
                              const std::optional<store::LabelSetRecord>& labels_from);

/// "loam" or "loam-dynamic-aware" (the kinds stored with trajectories).
const char* trajectoryKind(bool dynamic_aware);

struct StoredRun {
  odometry::OdometryRun run;
  std::int64_t trajectory_id = 0;
};

/// The side-by-side comparison: LOAM, and with a label set dynamic-aware LOAM leaving that set's
/// moving points out, both stored. The map is kept for the last run only (the one shown).
std::vector<StoredRun> compareOdometry(store::Project& project, std::int64_t sequence_id,
                                       std::optional<std::int64_t> label_set,
                                       odometry::OdometryOptions options,
                                       const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
