#include "core/pipeline/odometry_in_project.hpp"

#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/scan/sequence.hpp"

namespace dynalabel::pipeline {

odometry::LabelLookup labelSetLookup(store::Project& project, std::int64_t set) {
  project.labelSet(set);  // throws for an unknown set before the run starts
  // Called from the odometry's reading threads, while nothing else uses the project. Its
  // connection has no mutex of its own (SQLITE_OPEN_NOMUTEX): the lookups take turns here.
  auto turns = std::make_shared<std::mutex>();
  return [&project, set, turns](std::size_t i) {
    const std::lock_guard<std::mutex> lock(*turns);
    return project.loadLabels(set, i);
  };
}

const char* trajectoryKind(bool dynamic_aware) {
  return dynamic_aware ? "loam-dynamic-aware" : "loam";
}

std::int64_t storeOdometryRun(store::Project& project, std::int64_t sequence_id,
                              const odometry::OdometryRun& run,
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

std::vector<StoredRun> compareOdometry(store::Project& project, std::int64_t sequence_id,
                                       std::optional<std::int64_t> label_set,
                                       odometry::OdometryOptions options,
                                       const jobs::JobContext& context) {
  const auto sequence = openSequence(project.sequence(sequence_id).path);
  std::optional<store::LabelSetRecord> set;
  if (label_set) set = project.labelSet(*label_set);
  std::vector<StoredRun> runs;
  options.keep_map = !set;
  runs.push_back({odometry::runOdometry(*sequence, {}, options, context), 0});
  runs.back().trajectory_id = storeOdometryRun(project, sequence_id, runs.back().run, std::nullopt);
  if (set) {
    options.keep_map = true;
    runs.push_back(
        {odometry::runOdometry(*sequence, labelSetLookup(project, set->id), options, context), 0});
    runs.back().trajectory_id = storeOdometryRun(project, sequence_id, runs.back().run, set);
  }
  return runs;
}

}  // namespace dynalabel::pipeline
