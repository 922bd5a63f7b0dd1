#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/pipeline/import_sequence.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::cli {

void addImportCommand(CLI::App& app) {
  struct Options {
    std::string path, project, location, labels_as;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("import", "Register a sequence (and optionally its labels) in a project");
  cmd->add_option("path", opt->path, "Sequence (SemanticKITTI folder, PCD folder or .bag)")
      ->required();
  cmd->add_option("--project", opt->project, "Project file (*.dlproj; created when missing)")
      ->required();
  cmd->add_option("--location", opt->location,
                  "Where it was recorded (for leave-one-location-out splits)");
  cmd->add_option("--labels-as", opt->labels_as,
                  "Import the sequence's labels as a label set: ground_truth or auto");
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    const auto sequence = openSequence(opt->path);
    store::Project project(opt->project, store::Project::Mode::CreateOrOpen);
    std::optional<pipeline::ImportedLabels> labels;
    if (!opt->labels_as.empty()) {
      labels.emplace();
      labels->kind = store::parseLabelSetKind(opt->labels_as);
    }
    pipeline::ImportOutcome outcome;
    {
      ProgressPrinter progress(opt->json);
      outcome =
          pipeline::importSequence(project, *sequence, opt->location, labels, progress.context());
    }
    const std::int64_t id = outcome.sequence_id;
    const bool known = outcome.already_registered;
    nlohmann::json result = {{"project", project.path()},
                             {"sequence_id", id},
                             {"scans", sequence->size()},
                             {"already_registered", known}};
    if (labels) {
      result["label_set_id"] = outcome.label_set_id;
      result["labelled_scans"] = outcome.labelled_scans;
    }
    if (opt->json)
      printJson(result);
    else
      std::cerr << "sequence " << id << (known ? " (already registered)" : "") << " in "
                << project.path() << "\n";
  });
}

}  // namespace dynalabel::cli
