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
    occupancy::Labeler labeler(*sequence, config);
    std::optional<io::LabelFolder> out;
    if (!opt->out.empty()) out.emplace(std::filesystem::path(opt->out) / "labels");
    std::unique_ptr<store::Project> project;
    std::int64_t set = 0, job = 0;
    if (!opt->project.empty()) {
      project = std::make_unique<store::Project>(opt->project, store::Project::Mode::CreateOrOpen);
      const auto sequence_id = project->addSequence(*sequence, opt->location);
      nlohmann::json params = {{"labeler", labeler.config().toJson()}, {"complete", false}};
      set = project->createLabelSet(sequence_id, store::LabelSetKind::Auto, "auto", "dynalabel-cli",
                                    params.dump());
      job = project->createJob(
          "label", nlohmann::json({{"sequence_id", sequence_id}, {"label_set_id", set}}).dump());
      project->updateJob(job, "running", 0.0, "");
    }
    occupancy::LabelerStats stats;
    try {
      ProgressPrinter progress(opt->json);
      const std::filesystem::path flags_dir = std::filesystem::path(opt->out) / "flags";
      if (opt->flags && out) std::filesystem::create_directories(flags_dir);
      stats = labeler.run(progress.context(), [&](occupancy::LabeledScan&& s) {
        if (out) out->write(s.index, s.labels);
        if (opt->flags && out)
          writeFileAtomically(flags_dir / (io::SemanticKittiWriter::scanName(s.index) + ".bin"),
                              s.flags.data(), s.flags.size());
        if (project) {
          project->storeLabels(set, s.index, s.labels);
          project->storeFlags(set, s.index, s.flags);
        }
      });
    } catch (const std::exception& e) {
      // What was labelled so far stays in the project; the job says how it ended.
      if (project)
        project->updateJob(job, dynamic_cast<const Cancelled*>(&e) ? "cancelled" : "failed", 0.0,
                           "", e.what());
      throw;
    }
    const nlohmann::json result = {{"sequence", sequence->info().path},
                                   {"scans", stats.scans},
                                   {"labels", out ? out->path().string() : std::string()},
                                   {"label_set_id", set},
                                   {"seconds_per_scan", stats.seconds_per_scan},
                                   {"free_space_seconds", stats.free_space_seconds},
                                   {"occupancy_seconds", stats.occupancy_seconds},
                                   {"dynamic_points", stats.dynamic_points},
                                   {"dynamic_objects", stats.dynamic_objects},
                                   {"tracks", stats.tracks.size()},
                                   {"tracked_points", stats.tracked_points},
                                   {"voxel_blocks", stats.voxel_blocks},
                                   {"grid_megabytes", static_cast<double>(stats.grid_bytes) / 1e6},
                                   {"free_voxels", stats.free_voxels},
                                   {"occupied_voxels", stats.occupied_voxels},
                                   {"poses_refined", stats.poses_refined},
                                   {"pose_median_correction_m", stats.pose_median_correction_m},
                                   {"pose_check_seconds", stats.pose_check_seconds},
                                   {"sequence_notes", sequence->info().notes},
                                   {"max_range_reason", stats.max_range_reason},
                                   {"labeler", labeler.config().toJson()}};
    if (out) {
      writeFileAtomically(std::filesystem::path(opt->out) / "labeler.json", result.dump(2) + "\n");
      if (labeler.config().tracks)
        writeFileAtomically(std::filesystem::path(opt->out) / "tracks.json",
                            tracking::toJson(stats.tracks, stats.grid_offset).dump() + "\n");
    }
    if (project) {
      project->updateLabelSetParams(set,
                                    nlohmann::json({{"labeler", labeler.config().toJson()},
                                                    {"complete", true},
                                                    {"seconds_per_scan", stats.seconds_per_scan},
                                                    {"poses_refined", stats.poses_refined}})
                                        .dump());
      project->updateJob(job, "done", 1.0, "", "", result.dump());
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
