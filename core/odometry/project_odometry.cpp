#include "core/odometry/project_odometry.hpp"

#include <nlohmann/json.hpp>

namespace dynalabel::odometry {

LabelLookup labelSetLookup(store::Project& project, std::int64_t set) {
  project.labelSet(set);  // throws for an unknown set before the run starts
  return [&project, set](std::size_t i) { return project.loadLabels(set, i); };
}

const char* trajectoryKind(bool dynamic_aware) {
  return dynamic_aware ? "loam-dynamic-aware" : "loam";
}

std::int64_t storeOdometryRun(store::Project& project, std::int64_t sequence_id,
                              const OdometryRun& run,
                              const std::optional<store::LabelSetRecord>& labels_from) {
  const std::string kind = trajectoryKind(run.dynamic_aware);
  const std::string name =
      run.dynamic_aware && labels_from
          ? kind + " (" + labels_from->name + " #" + std::to_string(labels_from->id) + ")"
          : kind;
  return project.storeTrajectory(
      sequence_id, name, kind,
      labels_from ? std::optional<std::int64_t>(labels_from->id) : std::nullopt, run.trajectory,
      toJson(run).dump());
}

}  // namespace dynalabel::odometry
