#include "core/pipeline/import_sequence.hpp"

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::pipeline {

ImportOutcome importSequence(store::Project& project, const Sequence& sequence,
                             const std::string& location,
                             const std::optional<ImportedLabels>& labels,
                             const jobs::JobContext& context) {
  ImportOutcome outcome;
  outcome.already_registered = project.findSequence(sequence.info().path).has_value();
  outcome.sequence_id = project.addSequence(sequence, location);
  if (!labels) return outcome;
  if (labels->kind != store::LabelSetKind::GroundTruth && labels->kind != store::LabelSetKind::Auto)
    fail("labels are imported as ground truth or as automatic labels");
  if (sequence.info().labelled_scans == 0)
    fail(sequence.info().path + ": the sequence has no labels to import");
  const std::string name =
      labels->name.empty() ? "imported " + store::toString(labels->kind) : labels->name;
  const std::string params = labels->params.empty()
                                 ? nlohmann::json({{"imported_from", sequence.info().path},
                                                   {"format", sequence.info().format}})
                                       .dump()
                                 : labels->params;
  outcome.label_set_id =
      project.createLabelSet(outcome.sequence_id, labels->kind, name, labels->author, params);
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    context.throwIfCancelled();
    if (auto l = sequence.readLabels(i)) {
      project.storeLabels(outcome.label_set_id, i, *l);
      ++outcome.labelled_scans;
    }
    context.report("import labels", i + 1, sequence.size());
  }
  return outcome;
}

}  // namespace dynalabel::pipeline
