#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/evaluation/trajectory_metrics.hpp"
#include "core/io/label_folder.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/pipeline/odometry_in_project.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::cli {
namespace {

std::vector<double> parseLengths(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size() || out.back() <= 0.0) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      fail("--segments: '" + item + "' is not a positive length in metres");
    }
  }
  if (out.empty()) fail("--segments is empty");
  return out;
}

void printErrors(const evaluation::TrajectoryErrors& e) {
  std::printf("%10s %9s %14s %12s\n", "segment m", "segments", "translation %", "rotation deg/m");
  for (const auto& s : e.segments)
    std::printf("%10.1f %9zu %14.3f %12.4f\n", s.length_m, s.segments, s.translation_percent,
                s.rotation_deg_per_m);
  std::printf(
      "mean relative error %.3f %% / %.4f deg/m over %zu poses (%.1f m); ATE RMSE %.3f m; step "
      "error at mapping scans %.3f m, elsewhere %.3f m\n",
      e.mean_translation_percent, e.mean_rotation_deg_per_m, e.matched_poses, e.path_length_m,
      e.ate_rmse_m, e.mapping_step_error_mean_m, e.other_step_error_mean_m);
}

}  // namespace

void addOdometryCommand(CLI::App& app) {
  struct Options {
    std::string path, labels, project, out, format;
    std::int64_t set = -1;
    bool dynamic_aware = false, gt_labels = false, json = false, inline_only = false;
    int mapping_period = 10;
    int deskew_passes = 1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "odometry", "LOAM odometry and mapping; --dynamic-aware drops features on moving objects");
  cmd->add_option("path", opt->path, "Sequence (SemanticKITTI folder, PCD folder or .bag)");
  cmd->add_option("--out", opt->out, "Trajectory file to write (.txt KITTI, .tum TUM)")->required();
  cmd->add_option("--format", opt->format, "kitti or tum (default: from the file name)");
  cmd->add_flag("--dynamic-aware", opt->dynamic_aware,
                "Dynamic-object-aware LOAM: needs --labels, --gt-labels or --project with --set");
  cmd->add_option("--labels", opt->labels, "Folder of .label files (or holding labels/)");
  cmd->add_flag("--gt-labels", opt->gt_labels, "Use the sequence's own ground-truth labels");
  cmd->add_option("--project", opt->project,
                  "Project: labels from --set, and the trajectory is stored in it");
  cmd->add_option("--set", opt->set, "Label set id (with --project)");
  cmd->add_option("--mapping-period", opt->mapping_period,
                  "Scan-to-map matching at every n-th scan (LOAM: 10, i.e. 1 Hz)")
      ->capture_default_str();
  cmd->add_option("--deskew-passes", opt->deskew_passes,
                  "Run the recorded sequence N times, undistorting each sweep with the motion the "
                  "pass before estimated over it (1: online LOAM)")
      ->capture_default_str();
  cmd->add_flag("--single-thread", opt->inline_only,
                "Read and extract features on the main thread too (one core)");
  cmd->add_flag("--json", opt->json, "Print a JSON summary on stdout");
  cmd->callback([opt] {
    std::unique_ptr<store::Project> project;
    std::optional<store::LabelSetRecord> set;
    if (!opt->project.empty()) {
      project = std::make_unique<store::Project>(opt->project, store::Project::Mode::Open);
      if (opt->set >= 0) set = project->labelSet(opt->set);
    } else if (opt->set >= 0) {
      fail("--set needs --project");
    }
    if (opt->path.empty()) {
      if (!set) fail("give the sequence path (or --project with --set)");
      opt->path = project->sequence(set->sequence_id).path;
    }
    const auto sequence = openSequence(opt->path);
    std::optional<store::SequenceRecord> record;
    if (project) {
      record = project->findSequence(sequence->info().path);
      if (set && (!record || record->id != set->sequence_id))
        fail("label set " + std::to_string(set->id) + " does not belong to " + opt->path);
    }
    const int sources = (opt->labels.empty() ? 0 : 1) + (opt->gt_labels ? 1 : 0) + (set ? 1 : 0);
    if (opt->dynamic_aware && sources != 1)
      fail("--dynamic-aware needs exactly one of --labels, --gt-labels or --project with --set");
    if (!opt->dynamic_aware && sources > 0) fail("labels are only used with --dynamic-aware");
    if (opt->mapping_period < 1) fail("--mapping-period must be at least 1");

    odometry::LabelLookup labels;
    std::unique_ptr<io::LabelFolder> folder;
    if (!opt->labels.empty()) {
      folder = std::make_unique<io::LabelFolder>(opt->labels);
      labels = [&](std::size_t i) -> std::optional<Labels> {
        if (!folder->has(i)) return std::nullopt;
        return folder->read(i, sequence->readScan(i).size());
      };
    } else if (opt->gt_labels) {
      labels = [&](std::size_t i) { return sequence->readLabels(i); };
    } else if (set) {
      labels = pipeline::labelSetLookup(*project, set->id);
    }
    odometry::OdometryOptions options;
    options.loam.mapping_period = opt->mapping_period;
    options.threads = opt->inline_only ? 0 : 1;
    options.deskew_passes = opt->deskew_passes;
    odometry::OdometryRun run;
    {
      ProgressPrinter progress(opt->json);
      run = odometry::runOdometry(*sequence, labels, options, progress.context());
    }
    const auto format = opt->format.empty() ? io::outputTrajectoryFormat(opt->out)
                                            : io::parseTrajectoryFormat(opt->format);
    io::writeTrajectory(opt->out, run.trajectory, format);

    nlohmann::json result = odometry::toJson(run);
    result["sequence"] = sequence->info().path;
    result["trajectory"] = opt->out;
    if (!sequence->trajectory().empty()) {
      const auto errors = evaluation::evaluateTrajectory(run.trajectory, posesAtScans(*sequence));
      result["against_sequence_poses"] = evaluation::toJson(errors);
    }
    if (project && record)
      result["trajectory_id"] = pipeline::storeOdometryRun(*project, record->id, run, set);
    if (run.scans_without_labels)
      std::cerr << "warning: " << run.scans_without_labels
                << " scans have no labels and were treated as static\n";
    if (opt->json) {
      printJson(result);
      return;
    }
    std::cerr << (run.dynamic_aware ? "dynamic-aware LOAM" : "LOAM") << ": " << run.steps.size()
              << " scans, " << run.odometrySecondsPerScan() * 1e3 << " ms/scan odometry, "
              << "mean scan-to-map correction " << run.meanCorrection() << " m; wrote " << opt->out
              << "\n";
    if (result.contains("against_sequence_poses"))
      std::cerr << "against the sequence's poses: "
                << result["against_sequence_poses"]["mean_translation_percent"].get<double>()
                << " % mean relative translation error\n";
  });
}

void addTrajEvalCommand(CLI::App& app) {
  struct Options {
    std::string est, gt, segments;
    bool kitti = false, by_index = false, json = false;
    std::size_t mapping_period = 10;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("traj-eval", "Relative (KITTI-style) and absolute trajectory errors");
  cmd->add_option("--est", opt->est, "Estimated trajectory (KITTI .txt or TUM .tum)")->required();
  cmd->add_option("--gt", opt->gt, "Ground truth: a trajectory file or a sequence with poses")
      ->required();
  cmd->add_option("--segments", opt->segments,
                  "Segment lengths in metres, comma-separated (default 0.5,1,2,20)");
  cmd->add_flag("--kitti-segments", opt->kitti, "KITTI's 100..800 m segments, every 10th pose");
  cmd->add_flag("--by-index", opt->by_index,
                "Pair poses by line instead of by stamp (always for KITTI files)");
  cmd->add_option("--mapping-period", opt->mapping_period,
                  "Scan-to-map period for the jump statistics (0: none)")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    namespace fs = std::filesystem;
    const auto est_format = io::guessTrajectoryFormat(opt->est);
    const Trajectory estimate = io::readTrajectory(opt->est, est_format);
    Trajectory truth;
    bool truth_has_stamps = true;
    if (fs::is_directory(opt->gt) || fs::path(opt->gt).extension() == ".bag") {
      const auto sequence = openSequence(opt->gt);
      if (sequence->trajectory().empty()) fail(opt->gt + " has no poses");
      truth = posesAtScans(*sequence);
    } else {
      const auto gt_format = io::guessTrajectoryFormat(opt->gt);
      truth = io::readTrajectory(opt->gt, gt_format);
      truth_has_stamps = gt_format == io::TrajectoryFormat::Tum;
    }
    evaluation::TrajectoryEvalOptions options;
    options.match_by_index =
        opt->by_index || est_format == io::TrajectoryFormat::Kitti || !truth_has_stamps;
    options.mapping_period = opt->mapping_period;
    if (!opt->segments.empty()) options.segment_lengths_m = parseLengths(opt->segments);
    if (opt->kitti) {
      options.segment_lengths_m = evaluation::kittiSegmentLengths();
      options.start_step = 10;
    }
    const auto errors = evaluation::evaluateTrajectory(estimate, truth, options);
    if (opt->json) {
      auto j = evaluation::toJson(errors);
      j["matched_by"] = options.match_by_index ? "index" : "stamp";
      printJson(j);
      return;
    }
    printErrors(errors);
  });
}

}  // namespace dynalabel::cli
