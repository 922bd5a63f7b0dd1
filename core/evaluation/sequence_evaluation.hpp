#pragma once
// A whole sequence evaluated against its ground truth, wherever the labels come from (label
// files, a project's sets): one protocol for `eval`, the GUI's IoU review and training validation.
#include <cstddef>
#include <functional>
#include <optional>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/evaluation/travelled_objects.hpp"
#include "core/jobs/job.hpp"

namespace dynalabel::evaluation {

/// The predicted labels of scan i, which has `points` points (nullopt: none for that scan).
using PredictionLookup = std::function<std::optional<Labels>(std::size_t i, std::size_t points)>;

/// Every scan with both ground truth and a prediction, evaluated and summarized; objects that
/// travel less than `options.min_travel_m` left out when it is set. Throws Error when no scan
/// has both.
SequenceMetrics evaluateSequence(const Sequence& sequence, const PredictionLookup& predicted,
                                 const TruthLookup& truth, const EvalOptions& options,
                                 const jobs::JobContext& context = {});

}  // namespace dynalabel::evaluation
