#include "core/evaluation/sequence_evaluation.hpp"

#include "core/common/error.hpp"

namespace dynalabel::evaluation {

SequenceMetrics evaluateSequence(const Sequence& sequence, const PredictionLookup& predicted,
                                 const TruthLookup& truth, const EvalOptions& options,
                                 const jobs::JobContext& context) {
  std::optional<std::set<Label>> travelled;
  if (options.min_travel_m > 0.0)
    travelled = objectsThatTravel(sequence, truth, options.min_travel_m);
  std::vector<ScanMetrics> scans;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    context.throwIfCancelled();
    context.report("evaluate", i + 1, sequence.size());
    const auto gt = truth(i);
    if (!gt) continue;
    const Scan scan = sequence.readScan(i);
    const auto pred = predicted(i, scan.size());
    if (!pred) continue;
    scans.push_back(evaluateScan(scan, *pred, *gt, options, i, travelled ? &*travelled : nullptr));
  }
  if (scans.empty()) fail("no scan has both predicted and ground-truth labels");
  return summarize(std::move(scans));
}

}  // namespace dynalabel::evaluation
