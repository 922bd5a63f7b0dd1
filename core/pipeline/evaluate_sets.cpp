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
  project.storeMetrics(predicted, truth, metrics,
                       evaluation::toJson(metrics, options, false)["protocol"].dump());
  return metrics;
}

}  // namespace dynalabel::pipeline
