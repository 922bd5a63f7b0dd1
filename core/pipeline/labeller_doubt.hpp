#pragma once
// Where the labeller itself was unsure, scan by scan, to review what is likely wrong first: the
// objects whose share of candidate points lies near the validation threshold, the tracks whose
// moving/static call flips, and where a 3D-MiniNet set disagrees with the automatic labels.
#include <cstdint>
#include <optional>
#include <vector>

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

struct ScanDoubt {
  std::size_t scan = 0;
  /// Objects (tracks in this scan) whose candidate share is within kNearThreshold of the
  /// labeller's min_candidate_ratio.
  std::size_t near_threshold = 0;
  /// Tracks whose moving/static call here differs from the scan before.
  std::size_t flipping = 0;
  /// Share of points labelled in both sets that the model set calls differently (no model: none).
  std::optional<double> model_disagreement;
  /// The ranking: one per object near the threshold or flipping, one per 5 % disagreement.
  double score() const {
    return static_cast<double>(near_threshold + flipping) +
           (model_disagreement ? 20.0 * *model_disagreement : 0.0);
  }
};

/// How near the validation threshold a candidate share counts as doubtful.
inline constexpr double kNearThreshold = 0.15;

/// Every scan of the automatic set `auto_set` (its flags, tracks and parameters), against
/// `model_set` when given. Scans without the labeller's flags are left out.
std::vector<ScanDoubt> labellerDoubt(store::Project& project, std::int64_t auto_set,
                                     std::optional<std::int64_t> model_set);

}  // namespace dynalabel::pipeline
