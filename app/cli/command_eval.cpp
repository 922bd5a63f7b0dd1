#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/evaluation/segmentation_metrics.hpp"
#include "core/evaluation/sequence_evaluation.hpp"
#include "core/io/label_folder.hpp"
#include "core/pipeline/evaluate_sets.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::cli {

void addEvalCommand(CLI::App& app) {
  struct Options {
    std::string pred, gt, project;
    std::int64_t pred_set = -1, gt_set = -1;
    evaluation::EvalOptions eval;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("eval", "IoU, precision and recall of moving points against ground truth");
  cmd->add_option("--pred", opt->pred, "Folder of predicted .label files (or holding labels/)");
  cmd->add_option(
      "--gt", opt->gt,
      "Sequence with ground truth (SemanticKITTI labels, DOALS indices.csv, PCD label field)");
  cmd->add_option("--project", opt->project,
                  "Compare two label sets of a project instead (stored in its metrics)");
  cmd->add_option("--pred-set", opt->pred_set, "Predicted label set id (with --project)");
  cmd->add_option("--gt-set", opt->gt_set, "Ground-truth label set id (with --project)");
  cmd->add_option("--min-range", opt->eval.min_range_m, "Ignore points closer than this (m)")
      ->capture_default_str();
  cmd->add_option("--max-range", opt->eval.max_range_m, "Ignore points farther than this (m)")
      ->capture_default_str();
  cmd->add_flag(
      "--persons-dynamic", opt->eval.persons_dynamic,
      "Count standing persons (class 30) as dynamic, as appearance-based annotation does");
  cmd->add_option("--min-travel", opt->eval.min_travel_m,
                  "Leave out moving objects whose centroid travels less than this (m) in the "
                  "sequence: a short clip shows no motion of a slow one")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    evaluation::SequenceMetrics metrics;
    if (!opt->project.empty()) {
      if (opt->pred_set < 0 || opt->gt_set < 0) fail("--project needs --pred-set and --gt-set");
      store::Project project(opt->project, store::Project::Mode::Open);
      metrics = pipeline::evaluateSets(project, opt->pred_set, opt->gt_set, opt->eval);
    } else {
      if (opt->pred.empty() || opt->gt.empty())
        fail("give --pred and --gt, or --project with --pred-set and --gt-set");
      const auto sequence = openSequence(opt->gt);
      const io::LabelFolder pred(opt->pred);
      // Every scan with ground truth needs a prediction: a missing file is an error.
      metrics = evaluation::evaluateSequence(
          *sequence, [&](std::size_t i, std::size_t points) { return pred.read(i, points); },
          [&](std::size_t i) { return sequence->readLabels(i); }, opt->eval);
    }
    if (opt->json) {
      printJson(evaluation::toJson(metrics, opt->eval));
      return;
    }
    std::printf("%6s %8s %10s %8s %10s\n", "scan", "IoU", "precision", "recall", "points");
    for (const auto& s : metrics.scans)
      std::printf("%6zu %8.3f %10.3f %8.3f %10zu\n", s.scan, s.confusion.iou(),
                  s.confusion.precision(), s.confusion.recall(), s.evaluated_points);
    std::printf(
        "DOALS protocol (%.1f-%.1f m, %zu scans): IoU %.3f +- %.3f, precision %.3f +- %.3f, recall "
        "%.3f +- %.3f\n",
        opt->eval.min_range_m, opt->eval.max_range_m, metrics.scans.size(), metrics.iou.mean,
        metrics.iou.std, metrics.precision.mean, metrics.precision.std, metrics.recall.mean,
        metrics.recall.std);
    std::printf("SemanticKITTI-MOS protocol (pooled): IoU %.3f, precision %.3f, recall %.3f\n",
                metrics.pooled.iou(), metrics.pooled.precision(), metrics.pooled.recall());
    for (const auto& [band, c] : metrics.pooled_by_range)
      std::printf("  %5.1f-%5.1f m: IoU %.3f, precision %.3f, recall %.3f (%llu moving points)\n",
                  band.from_m, band.to_m, c.iou(), c.precision(), c.recall(),
                  static_cast<unsigned long long>(c.tp + c.fn));
    if (metrics.slow_moving > 0)
      std::printf("left out: %zu moving points of objects that travel less than %.2f m\n",
                  metrics.slow_moving, opt->eval.min_travel_m);
    if (metrics.unlabeled_predictions > 0)
      std::printf("left out: %zu points the prediction leaves unlabeled (%zu of them moving)\n",
                  metrics.unlabeled_predictions, metrics.unlabeled_moving);
  });
}

}  // namespace dynalabel::cli
