#pragma once
// Registering a sequence in a project (`dynalabel-cli import`, the GUI's Add sequence, the demo),
// with its own labels stored as a label set when asked.
#include <cstdint>
#include <optional>
#include <string>

#include "core/jobs/job.hpp"
#include "core/store/project.hpp"

namespace dynalabel {
class Sequence;
}

namespace dynalabel::pipeline {

/// How the sequence's own labels become a label set.
struct ImportedLabels {
  store::LabelSetKind kind = store::LabelSetKind::GroundTruth;  ///< ground truth or auto
  std::string name;  ///< empty: "imported ground_truth" (or "imported auto")
  std::string author = "import";
  std::string params;  ///< JSON; empty: where and in which format they were read
};

struct ImportOutcome {
  std::int64_t sequence_id = 0;
  bool already_registered = false;
  std::int64_t label_set_id = 0;  ///< 0 when no labels were imported
  std::size_t labelled_scans = 0;
};

/// Registers `sequence` (a known path keeps its id). With `labels`, every scan that has labels
/// stores them in a new set; throws Error when the sequence has none.
ImportOutcome importSequence(store::Project& project, const Sequence& sequence,
                             const std::string& location,
                             const std::optional<ImportedLabels>& labels,
                             const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
