#include <iostream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/pipeline/dataset_export.hpp"
#include "core/store/project.hpp"

namespace dynalabel::cli {

void addExportCommand(CLI::App& app) {
  struct Options {
    std::string project, out, format = "semantickitti", split = "none";
    std::int64_t set = -1;
    bool only_accepted = false, force = false, json = false;
    double min_range = 0.0, max_range = -1.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "Export a curated dataset from a project");
  cmd->add_option("--project", opt->project, "Project file")->required();
  cmd->add_option("--out", opt->out, "Output folder (must be empty unless --force)")->required();
  cmd->add_option("--format", opt->format, "semantickitti, doals or pcd")->capture_default_str();
  cmd->add_option("--set", opt->set,
                  "Label set id (default per sequence: newest manual, else newest auto)");
  cmd->add_flag("--only-accepted", opt->only_accepted, "Only scans whose review is accepted");
  cmd->add_option("--split", opt->split, "none, leave-one-location-out or sequence")
      ->capture_default_str();
  cmd->add_option("--min-range", opt->min_range, "Clear labels of points closer than this (m)");
  cmd->add_option("--max-range", opt->max_range, "Clear labels of points farther than this (m)");
  cmd->add_flag("--force", opt->force, "Replace a non-empty output folder");
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    store::Project project(opt->project, store::Project::Mode::Open);
    pipeline::ExportOptions o;
    o.out_dir = opt->out;
    o.format = pipeline::parseFormat(opt->format);
    if (opt->set >= 0) o.label_set = opt->set;
    o.only_accepted = opt->only_accepted;
    o.split = pipeline::parseSplit(opt->split);
    o.min_range_m = opt->min_range;
    if (opt->max_range > 0) o.max_range_m = opt->max_range;
    o.force = opt->force;
    pipeline::ExportSummary summary;
    {
      ProgressPrinter progress(opt->json);
      summary = pipeline::exportDataset(project, o, progress.context());
    }
    if (opt->json)
      printJson({{"sequences", summary.sequences},
                 {"scans", summary.scans},
                 {"manifest", summary.manifest}});
    else
      std::cerr << "exported " << summary.scans << " scans of " << summary.sequences
                << " sequences; manifest " << summary.manifest << "\n";
  });
}

}  // namespace dynalabel::cli
