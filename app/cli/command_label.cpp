#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/label_folder.hpp"
#include "core/io/semantic_kitti.hpp"
#include "core/occupancy/labeler.hpp"
#include "core/pipeline/label_sequence.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"
#include "core/tracking/track_json.hpp"

namespace dynalabel::cli {

void addLabelCommand(CLI::App& app) {
  struct Options {
    std::string path, out, config, project, location;
    int threads = -1;
    bool naive = false, json = false, flags = false;
    std::string refine;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "label", "Label moving objects automatically (occupancy grid, two passes)");
  cmd->add_option("path", opt->path, "Sequence (SemanticKITTI folder, PCD folder or .bag)")
      ->required();
  cmd->add_option("--out", opt->out, "Output folder: labels/NNNNNN.label and labeler.json");
  cmd->add_option("--project", opt->project,
                  "Also store the labels as an 'auto' label set in this project");
  cmd->add_option("--location", opt->location,
                  "Location of the sequence when it is new to the project");
  cmd->add_option("--config", opt->config, "Labeler parameters (YAML or JSON)");
  cmd->add_option("--threads", opt->threads,
                  "Threads (1: single-threaded; default from config: all cores)");
  cmd->add_flag("--naive", opt->naive, "Naive ray-tracing baseline: one pass, no blocked voxels");
  cmd->add_option("--refine-poses", opt->refine,
                  "auto (refine when ICP disagrees with the poses), always or never");
  cmd->add_flag("--flags", opt->flags,
                "Also write flags/NNNNNN.bin: per-point candidate/ground/cluster bits");
  cmd->add_flag("--json", opt->json, "Print a JSON summary on stdout");
  cmd->callback([opt] {
    occupancy::LabelerConfig config = opt->config.empty()
                                          ? occupancy::LabelerConfig{}
                                          : occupancy::LabelerConfig::fromFile(opt->config);
    if (opt->naive) {
      config.two_passes = false;
      config.block_discontinuities = false;
      config.block_neighbours = false;
    }
    if (opt->threads >= 0) config.threads = opt->threads;
    if (!opt->refine.empty()) config.refine_poses = opt->refine;
    config.validate("--refine-poses");
    if (opt->out.empty() && opt->project.empty()) fail("give --out, --project or both");
    const auto sequence = openSequence(opt->path);
    std::optional<io::LabelFolder> out;
    if (!opt->out.empty()) out.emplace(std::filesystem::path(opt->out) / "labels");
    const std::filesystem::path flags_dir = std::filesystem::path(opt->out) / "flags";
    if (opt->flags && out) std::filesystem::create_directories(flags_dir);
    std::unique_ptr<store::Project> project;
    pipeline::LabelTarget target;
    target.author = "dynalabel-cli";
    if (!opt->project.empty()) {
      project = std::make_unique<store::Project>(opt->project, store::Project::Mode::CreateOrOpen);
      target.project = project.get();
      target.sequence_id = project->addSequence(*sequence, opt->location);
    }
    pipeline::LabelOutcome outcome;
    {
      ProgressPrinter progress(opt->json);
      outcome = pipeline::labelSequence(
          *sequence, config, target, progress.context(), [&](const occupancy::LabeledScan& s) {
            if (!out) return;
            out->write(s.index, s.labels);
            if (opt->flags)
              writeFileAtomically(flags_dir / (io::SemanticKittiWriter::scanName(s.index) + ".bin"),
                                  s.flags.data(), s.flags.size());
          });
    }
    const occupancy::LabelerStats& stats = outcome.stats;
    nlohmann::json result = pipeline::labelReport(*sequence, outcome);
    result["labels"] = out ? out->path().string() : std::string();
    if (out) {
      writeFileAtomically(std::filesystem::path(opt->out) / "labeler.json", result.dump(2) + "\n");
      if (outcome.config.tracks)
        writeFileAtomically(std::filesystem::path(opt->out) / "tracks.json",
                            tracking::toJson(stats.tracks, stats.grid_offset).dump() + "\n");
    }
    if (opt->json) {
      printJson(result);
    } else {
      std::cerr << "labelled " << stats.scans << " scans in " << stats.seconds_per_scan
                << " s/scan: " << stats.dynamic_objects << " moving objects, "
                << stats.dynamic_points << " points; grid "
                << static_cast<double>(stats.grid_bytes) / 1e6 << " MB\n";
      if (!stats.pose_summary.empty()) std::cerr << stats.pose_summary << "\n";
      for (const auto& note : sequence->info().notes) std::cerr << "note: " << note << "\n";
    }
  });
}

}  // namespace dynalabel::cli
