#include "core/pipeline/evaluate_sets.hpp"

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/evaluation/sequence_evaluation.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {

evaluation::SequenceMetrics evaluateSets(store::Project& project, std::int64_t predicted,
                                         std::int64_t truth, const evaluation::EvalOptions& options,
                                         const jobs::JobContext& context) {
  const auto pred_set = project.labelSet(predicted), truth_set = project.labelSet(truth);
  if (pred_set.sequence_id != truth_set.sequence_id)
    fail("the two label sets belong to different sequences");
  const auto sequence = openSequence(project.sequence(pred_set.sequence_id).path);
  const auto metrics = evaluation::evaluateSequence(
      *sequence, [&](std::size_t i, std::size_t) { return project.loadLabels(predicted, i); },
      [&](std::size_t i) { return project.loadLabels(truth, i); }, options, context);
  project.storeMetrics(predicted, truth, metrics, evaluation::protocolJson(options).dump());
  return metrics;
}

std::vector<std::int64_t> MetricsRefresher::refresh(store::Project& project,
                                                    const Sequence& sequence,
                                                    std::int64_t predicted,
                                                    const std::vector<std::size_t>& scans) {
  std::vector<std::int64_t> updated;
  for (const std::int64_t truth : project.metricTruthSets(predicted)) {
    const auto stored = project.metricProtocol(predicted, truth);
    if (!stored) continue;
    auto protocol = nlohmann::json::parse(*stored, nullptr, false);
    if (!protocol.is_object()) protocol = nlohmann::json::object();
    const auto options = evaluation::protocolOptions(protocol);
    const std::set<Label>* travelled = nullptr;
    if (options.min_travel_m > 0.0) {
      const auto key = std::make_pair(truth, options.min_travel_m);
      auto found = travelled_.find(key);
      if (found == travelled_.end())
        found = travelled_
                    .emplace(key, evaluation::objectsThatTravel(
                                      sequence,
                                      [&](std::size_t i) { return project.loadLabels(truth, i); },
                                      options.min_travel_m))
                    .first;
      travelled = &found->second;
    }
    std::vector<evaluation::ScanMetrics> fresh;
    for (const std::size_t i : scans) {
      const auto gt = project.loadLabels(truth, i);
      const auto pred = project.loadLabels(predicted, i);
      if (!gt || !pred) continue;
      fresh.push_back(
          evaluation::evaluateScan(sequence.readScan(i), *pred, *gt, options, i, travelled));
    }
    if (fresh.empty()) continue;
    project.updateScanMetrics(predicted, truth, fresh);
    updated.push_back(truth);
  }
  return updated;
}

}  // namespace dynalabel::pipeline
