// train / infer: 3D-MiniNet trained on label sets of a project and run on a sequence.
#include <iostream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/learning/starter_model.hpp"
#include "core/pipeline/infer_sequence.hpp"
#include "core/pipeline/train_model.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::cli {
namespace {

std::vector<std::int64_t> parseIds(const std::string& list, const char* what) {
  std::vector<std::int64_t> ids;
  std::size_t pos = 0;
  while (pos < list.size()) {
    std::size_t end = list.find(',', pos);
    if (end == std::string::npos) end = list.size();
    try {
      ids.push_back(std::stoll(list.substr(pos, end - pos)));
    } catch (const std::exception&) {
      fail(std::string(what) + ": expected label set ids like 3,4,7");
    }
    pos = end + 1;
  }
  return ids;
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  struct Options {
    learning::TrainConfig config;
    // The options that name a setting start from the core's defaults, not a second copy of them.
    std::string project, train_sets, val_sets, variant = learning::toString(config.variant), out,
                                               intensity;  // empty: see TrainConfig::intensity
    std::string residual_form;                             // empty: see TrainConfig::residual_form
    bool json = false, no_resume = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("train", "Train 3D-MiniNet on label sets of a project");
  cmd->add_option("--project", opt->project, "Project file")->required();
  cmd->add_option("--train-sets", opt->train_sets, "Label set ids to train on (comma separated)")
      ->required();
  cmd->add_option("--val-sets", opt->val_sets,
                  "Label set ids to validate on (held out, e.g. another location)");
  cmd->add_flag("--knn,!--no-knn", opt->config.validation_knn,
                "Validate the labels infer makes by default, the network's followed by the k-NN "
                "vote, and choose the model's threshold for them (on by default; --no-knn: for "
                "infer --no-knn)");
  cmd->add_option("--variant", opt->variant, "full, small or tiny")->capture_default_str();
  cmd->add_option("--epochs", opt->config.epochs, "Epochs")->capture_default_str();
  cmd->add_option("--batch", opt->config.batch, "Batch size")->capture_default_str();
  cmd->add_option("--learning-rate", opt->config.learning_rate, "Adam learning rate")
      ->capture_default_str();
  cmd->add_option("--final-lr-fraction", opt->config.final_learning_rate_fraction,
                  "Learning rate of the last epoch as a fraction of the first (cosine decay; "
                  "1: constant)")
      ->capture_default_str();
  cmd->add_option("--warmup-epochs", opt->config.warmup_epochs,
                  "Epochs over which the learning rate rises linearly to its start (fractions "
                  "allowed; 0: none)")
      ->capture_default_str();
  cmd->add_option("--init-from", opt->config.init_from,
                  "Start from this model's weights (fine-tuning; same variant; 'starter': the "
                  "model that ships with dynalabel, tiny, the one that compares scans with "
                  "--residual-scans 1,3,5)");
  cmd->add_option("--crop", opt->config.crop_columns, "Training crop width in columns")
      ->capture_default_str();
  cmd->add_option("--crops-per-scan", opt->config.crops_per_scan,
                  "Crops per training scan and epoch")
      ->capture_default_str();
  cmd->add_option("--intensity", opt->intensity,
                  "How intensity is fed: scan-rank (each return's rank in its scan: any sensor's "
                  "units), raw (one sensor's calibrated values) or none (not at all: for "
                  "training on simulated scans, whose reflectances are made up). Default: "
                  "scan-rank, or the starting model's with --init-from");
  cmd->add_option("--residual-scans", opt->config.residual_offsets,
                  "Compare each scan with the scans this many before it, one range residual "
                  "channel each (comma separated, e.g. 1,2,3; the sequences need poses). Tells "
                  "parked from driving cars, which one scan cannot; none by default")
      ->delimiter(',');
  cmd->add_option(
      "--residual-form", opt->residual_form,
      "How --residual-scans compares a point with an earlier scan: pixel (its range "
      "against the range in the same pixel), span (against the span of the ranges "
      "there and in the pixels around: a wall seen along the walk leaves none, nor "
      "does much of a slow walker) or both (the two channels for each earlier scan). "
      "Default: both, as the comparing starter, or the starting model's with --init-from");
  cmd->add_option("--height-jitter", opt->config.height_jitter_m,
                  "Augmentation: sensor height varied by up to this many metres")
      ->capture_default_str();
  cmd->add_flag("--height-reprojection", opt->config.height_jitter_reprojects,
                "The height jitter re-projects each crop as the moved sensor sees it (points "
                "change rows by their new elevation), not only every point's z");
  cmd->add_option("--scale-jitter", opt->config.scale_jitter,
                  "Augmentation: scene scaled by up to this fraction")
      ->capture_default_str();
  cmd->add_option("--pixel-dropout", opt->config.pixel_dropout,
                  "Augmentation: up to this fraction of the pixels emptied")
      ->capture_default_str();
  cmd->add_option("--residual-pose-noise", opt->config.residual_pose_noise_m,
                  "Augmentation for --residual-scans: the training scans are compared as though "
                  "their poses were off by this many metres per axis (normal deviation), as a "
                  "real sequence's are; 0: the poses as they are")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--residual-pose-noise-deg", opt->config.residual_pose_noise_deg,
                  "... and by this many degrees of rotation per axis")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--refine-poses", opt->config.residual_refine_poses,
                  "For --residual-scans: the poses refined by ICP where it finds them off "
                  "(auto), always refined (always, as infer takes them by default), or as they "
                  "are (never: a simulator's exact poses)")
      ->capture_default_str();
  cmd->add_option("--lovasz-weight", opt->config.lovasz_weight,
                  "Weight of the Lovász-softmax loss (a surrogate of 1 - IoU) added to the "
                  "cross-entropy (0: cross-entropy alone)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--batchnorm-crops", opt->config.batchnorm_crops,
                  "Training crops the batch normalizations' statistics are averaged over after "
                  "each epoch, rounded up to whole batches (0: their moving average)")
      ->capture_default_str();
  cmd->add_option("--average-last-epochs", opt->config.average_last_epochs,
                  "Write the mean of the weights after each of the last this many epochs, its "
                  "batch normalizations' statistics recomputed (0: the last epoch's weights)")
      ->capture_default_str();
  cmd->add_flag("--keep-best-epoch", opt->config.keep_best_epoch,
                "Write the weights of the epoch that validated best (needs --val-sets; not with "
                "--average-last-epochs)");
  cmd->add_option("--max-train-scans", opt->config.max_train_scans,
                  "Use at most this many training scans (0: all)");
  cmd->add_option("--threads", opt->config.threads, "Threads (0: all cores)");
  cmd->add_option("--seed", opt->config.seed, "Random seed")->capture_default_str();
  cmd->add_flag("--no-resume", opt->no_resume, "Start over even when a matching checkpoint exists");
  cmd->add_option("--out", opt->out, "Model file to write")->required();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    opt->config.variant = learning::parseVariant(opt->variant);
    opt->config.resume = !opt->no_resume;
    if (!opt->intensity.empty())
      opt->config.intensity = learning::parseIntensityEncoding(opt->intensity);
    if (!opt->residual_form.empty())
      opt->config.residual_form = parseResidualForm(opt->residual_form);
    if (!opt->config.init_from.empty())
      opt->config.init_from = learning::resolveModel(opt->config.init_from, executableDir(),
                                                     !opt->config.residual_offsets.empty());
    store::Project project(opt->project, store::Project::Mode::Open);
    learning::TrainReport report;
    {
      // The epochs' summaries reach stderr also with --json: a long run is watched.
      ProgressPrinter progress(opt->json, learning::kEpochStage);
      report =
          pipeline::trainFromProject(project, parseIds(opt->train_sets, "--train-sets"),
                                     opt->val_sets.empty() ? std::vector<std::int64_t>{}
                                                           : parseIds(opt->val_sets, "--val-sets"),
                                     opt->config, opt->out, progress.context());
    }
    nlohmann::json result = {{"model", opt->out},
                             {"variant", opt->variant},
                             {"residual_offsets", opt->config.residual_offsets},
                             {"intensity", learning::toString(report.intensity)},
                             {"residual_form", toString(report.residual_form)},
                             {"parameters", report.parameters},
                             {"train_scans", report.train_scans},
                             {"val_scans", report.val_scans},
                             {"resumed_from_epoch", report.resumed_from_epoch},
                             {"trivial_val_iou", report.trivial_val_iou},
                             {"seconds", report.seconds},
                             {"epochs", learning::epochsToJson(report.epochs)}};
    if (report.average.epochs > 0) result["average"] = learning::averageToJson(report.average);
    if (report.best_epoch.epoch > 0)
      result["best_epoch"] = learning::bestEpochToJson(report.best_epoch);
    result["moving_threshold"] = learning::thresholdToJson(report);
    if (!report.val_set_scores.empty())
      result["val_set_scores"] = learning::validationSetsToJson(report.val_set_scores);
    if (opt->json) {
      printJson(result);
      return;
    }
    std::cerr << "3D-MiniNet " << opt->variant << ": " << report.parameters << " parameters, "
              << report.train_scans << " training scans, " << report.seconds << " s\n";
    for (const auto& e : report.epochs)
      std::cerr << "  epoch " << e.epoch << ": loss " << e.train_loss << ", validation IoU "
                << e.val.iou << " after " << e.elapsed_seconds / 60.0 << " min\n";
    if (report.average.epochs > 0)
      std::cerr << "  written: the mean of the last " << report.average.epochs
                << " epochs' weights, validation IoU " << report.average.val.iou << "\n";
    if (report.best_epoch.epoch > 0)
      std::cerr << "  written: epoch " << report.best_epoch.epoch
                << "'s weights, the best validated, validation IoU " << report.best_epoch.val.iou
                << "\n";
    std::cerr << "  moving above probability " << report.moving_threshold;
    if (report.val_scans > 0)
      std::cerr << " (validation IoU " << report.threshold_val.iou << " there); with "
                << "--flip-average above " << report.flip_average_threshold << " (validation IoU "
                << report.flip_average_threshold_val.iou << ")";
    std::cerr << "\n";
    if (report.val_set_scores.size() > 1)
      for (const auto& set : report.val_set_scores)
        std::cerr << "    " << set.name << ", " << set.scans << " scans: validation IoU "
                  << set.val.iou << " (precision " << set.val.precision << ", recall "
                  << set.val.recall << ")\n";
  });
}

void addInferCommand(CLI::App& app) {
  struct Options {
    std::string project, model = learning::kStarterModelName;
    std::int64_t sequence = 0;
    pipeline::InferenceOptions inference;
    float threshold = 0.0f;  ///< 0: the model's
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "infer", "Run a trained 3D-MiniNet on a sequence into a 'model' label set");
  cmd->add_option("--project", opt->project, "Project file")->required();
  cmd->add_option("--model", opt->model,
                  "Model file from 'train' (default: a starter model that ships with dynalabel, "
                  "the one that compares scans where the sequence has poses)")
      ->capture_default_str();
  cmd->add_option("--sequence", opt->sequence, "Sequence id in the project")->required();
  cmd->add_flag("--knn,!--no-knn", opt->inference.predictor.knn,
                "k-NN post-processing on the 3D points: each point takes the vote of its nearest "
                "points in range around its pixel (on by default; --no-knn: the network's labels "
                "as they are)");
  cmd->add_flag("--flip-average", opt->inference.predictor.flip_average,
                "Also run the network on each scan's mirror image and average the two moving "
                "probabilities (about 1.7 times the time)");
  cmd->add_option("--threshold", opt->threshold,
                  "A point is moving above this moving probability (lower: more found, more "
                  "false alarms; default: the model's own, chosen on its validation scans)")
      ->check(CLI::Range(0.01f, 0.99f));
  cmd->add_option("--refine-poses", opt->inference.refine_poses,
                  "For a model that compares scans, the poses it compares them along: refined "
                  "by ICP (always), refined where ICP disagrees with them (auto), or as they are "
                  "(never)")
      ->capture_default_str();
  cmd->add_flag("--temporal-fusion,!--no-temporal-fusion", opt->inference.temporal_fusion,
                "Fuse each point's moving probability with its place's in the scans before and "
                "after, a Bayes filter along the sequence's poses (on where the sequence has "
                "poses; --no-temporal-fusion: each scan on its own)");
  cmd->add_flag("!--fuse-forward-only", opt->inference.fuse_both_directions,
                "Fuse with the scans before only, as a sensor running live would (default: "
                "also with the scans after, a second pass from the last scan back)");
  cmd->add_option("--threads", opt->inference.predictor.threads, "Threads (0: all cores)");
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    store::Project project(opt->project, store::Project::Mode::Open);
    const auto sequence = openSequence(project.sequence(opt->sequence).path);
    // The starter that compares scans where the sequence has the poses it needs.
    const std::string model =
        learning::resolveModel(opt->model, executableDir(), !sequence->trajectory().empty());
    if (opt->threshold > 0.0f) opt->inference.predictor.moving_threshold = opt->threshold;
    pipeline::InferenceReport report;
    {
      ProgressPrinter progress(opt->json);
      report = pipeline::inferSequence(project, opt->sequence, *sequence, model, opt->inference,
                                       "dynalabel-cli", progress.context());
    }
    const nlohmann::json result = {{"label_set_id", report.label_set_id},
                                   {"model", model},
                                   {"model_id", report.model_id},
                                   {"scans", report.scans},
                                   {"moving_points", report.moving_points},
                                   {"moving_threshold", report.moving_threshold},
                                   {"seconds_per_scan", report.network_seconds_per_scan},
                                   {"poses_refined", report.poses_refined},
                                   {"temporal_fusion", report.temporally_fused},
                                   {"fused_both_directions", report.fused_both_directions},
                                   {"pose_summary", report.pose_summary}};
    if (opt->json)
      printJson(result);
    else
      std::cerr << "label set " << report.label_set_id << ": " << report.network_seconds_per_scan
                << " s per scan"
                << (!report.temporally_fused       ? ", scan by scan"
                    : report.fused_both_directions ? ", fused over time in both directions"
                                                   : ", fused over time forwards")
                << (report.pose_summary.empty() ? "" : "; ") << report.pose_summary << "\n";
  });
}

}  // namespace dynalabel::cli
