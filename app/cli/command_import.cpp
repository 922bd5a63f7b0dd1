#include <iostream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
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
    const bool known = project.findSequence(sequence->info().path).has_value();
    const std::int64_t id = project.addSequence(*sequence, opt->location);
    nlohmann::json result = {{"project", project.path()},
                             {"sequence_id", id},
                             {"scans", sequence->size()},
                             {"already_registered", known}};
    if (!opt->labels_as.empty()) {
      const auto kind = store::parseLabelSetKind(opt->labels_as);
      if (kind != store::LabelSetKind::GroundTruth && kind != store::LabelSetKind::Auto)
        fail("--labels-as must be ground_truth or auto");
      if (sequence->info().labelled_scans == 0)
        fail(opt->path + ": the sequence has no labels to import");
      const nlohmann::json params = {{"imported_from", sequence->info().path},
                                     {"format", sequence->info().format}};
      const auto set =
          project.createLabelSet(id, kind, "imported " + opt->labels_as, "import", params.dump());
      ProgressPrinter progress(opt->json);
      const auto context = progress.context();
      std::size_t stored = 0;
      for (std::size_t i = 0; i < sequence->size(); ++i) {
        context.throwIfCancelled();
        if (auto labels = sequence->readLabels(i)) {
          project.storeLabels(set, i, *labels);
          ++stored;
        }
        context.report("import labels", i + 1, sequence->size());
      }
      result["label_set_id"] = set;
      result["labelled_scans"] = stored;
    }
    if (opt->json)
      printJson(result);
    else
      std::cerr << "sequence " << id << (known ? " (already registered)" : "") << " in "
                << project.path() << "\n";
  });
}

}  // namespace dynalabel::cli
