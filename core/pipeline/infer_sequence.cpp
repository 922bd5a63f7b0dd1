#include "core/pipeline/infer_sequence.hpp"

#include <chrono>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/learning/predictor.hpp"
#include "core/learning/temporal_fusion.hpp"
#include "core/pipeline/residual_poses.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {
using learning::ModelInfo;
using learning::Prediction;
using learning::Predictor;
namespace {

/// The pass backwards of a fusion in both directions over the set `report` made, fused forwards:
/// from the last scan back, fuses the network's `own` probabilities with the scans after each and
/// combines that with what the pass forwards stored. Counts the moving points; returns the
/// seconds it took, reading and storing left out. The set's parameters (`params`, as created)
/// say how many of its last scans were fused backwards, also where it is cancelled or fails
/// halfway; a process killed in it leaves them saying none.
double fuseBackwards(store::Project& project, InferenceReport& report, const Sequence& sequence,
                     std::vector<std::vector<std::uint8_t>> own, nlohmann::json params,
                     const jobs::JobContext& context) {
  learning::TemporalFusion backwards(sequence.sensor());
  const auto record = [&](std::size_t fused) {
    params["fused_both_directions"] = fused == sequence.size();
    params["scans_fused_backwards"] = fused;
    project.updateLabelSetParams(report.label_set_id, params.dump());
  };
  double seconds = 0.0;
  std::size_t fused = 0;
  try {
    for (std::size_t i = sequence.size(); i-- > 0;) {
      context.throwIfCancelled();
      Scan scan = sequence.readScan(i);
      auto forward = project.loadFlags(report.label_set_id, i);
      auto labels = project.loadLabels(report.label_set_id, i);
      if (!forward || !labels) fail("inference: scan " + std::to_string(i) + " was not stored");
      const auto start = std::chrono::steady_clock::now();
      deskew(scan, sequence.trajectory());
      std::vector<std::uint8_t> backward = own[i];
      Labels backward_labels = *labels;
      backwards.fuse(scan, backward, backward_labels, report.moving_threshold);
      backwards.combineDirections(*forward, own[i], *labels, report.moving_threshold);
      own[i] = {};  // done with
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (const Label l : *labels) report.moving_points += label::isMoving(l) ? 1 : 0;
      project.storeLabels(report.label_set_id, i, *labels);
      project.storeFlags(report.label_set_id, i, *forward);
      ++fused;
      context.report("fuse backwards", fused, sequence.size());
    }
  } catch (...) {
    try {
      record(fused);
    } catch (const std::exception&) {  // what stopped the pass is what the caller needs to hear
    }
    throw;
  }
  record(fused);
  return seconds;
}

}  // namespace

InferenceReport inferSequence(store::Project& project, std::int64_t sequence_id,
                              const std::string& model_path, const InferenceOptions& options,
                              const std::string& author, const jobs::JobContext& context) {
  const auto sequence = openSequence(project.sequence(sequence_id).path);
  return inferSequence(project, sequence_id, *sequence, model_path, options, author, context);
}

InferenceReport inferSequence(store::Project& project, std::int64_t sequence_id,
                              const Sequence& given, const std::string& model_path,
                              const InferenceOptions& options, const std::string& author,
                              const jobs::JobContext& context) {
  const Predictor predictor(model_path, options.predictor);
  const ModelInfo& info = predictor.info();
  if (info.rows != given.sensor().rings || info.columns != given.sensor().columns)
    fail(model_path + ": trained on " + std::to_string(info.rows) + " x " +
         std::to_string(info.columns) + " range images, the sequence has " +
         std::to_string(given.sensor().rings) + " x " + std::to_string(given.sensor().columns));
  InferenceReport report;
  const ResidualPoses poses(given, info.residual_offsets, options.refine_poses, context);
  report.poses_refined = poses.refined();
  report.pose_summary = poses.summary();
  const Sequence& sequence = poses.sequence();
  // Fails before any set is made.
  SequenceResiduals residuals(sequence, info.residual_offsets, info.residual_form);
  report.moving_threshold = predictor.movingThreshold();
  report.temporally_fused = options.temporal_fusion && !sequence.trajectory().empty();
  report.fused_both_directions = report.temporally_fused && options.fuse_both_directions;
  report.model_id =
      project.registerModel(model_path, learning::toString(info.variant), info.training.dump());
  const nlohmann::json params = {{"model", model_path},
                                 {"variant", learning::toString(info.variant)},
                                 {"knn", options.predictor.knn},
                                 {"flip_average", options.predictor.flip_average},
                                 {"moving_threshold", report.moving_threshold},
                                 {"residual_offsets", info.residual_offsets},
                                 {"residual_form", toString(info.residual_form)},
                                 {"refine_poses", options.refine_poses},
                                 {"poses_refined", report.poses_refined},
                                 {"temporal_fusion", report.temporally_fused},
                                 // Until the pass backwards has gone through every scan.
                                 {"fused_both_directions", false}};
  report.label_set_id = project.createLabelSet(
      sequence_id, store::LabelSetKind::Model, project.uniqueSetName(sequence_id, "3D-MiniNet"),
      author, params.dump(), std::nullopt, report.model_id);
  learning::TemporalFusion fusion(sequence.sensor());
  // The network's own probabilities, for the pass backwards.
  std::vector<std::vector<std::uint8_t>> own;
  if (report.fused_both_directions) own.reserve(sequence.size());
  double seconds = 0.0;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    context.throwIfCancelled();
    const Scan scan = sequence.readScan(i);
    const auto start = std::chrono::steady_clock::now();
    Prediction prediction = predictor.predict(scan, residuals.of(i, scan));
    if (report.fused_both_directions) own.push_back(prediction.probability);
    if (report.temporally_fused) {
      // Each point where it was when measured: a model that compares scans had it deskewed.
      const Scan* placed = residuals.deskewedScan(i);
      Scan deskewed;
      if (!placed) {
        deskewed = scan;
        deskew(deskewed, sequence.trajectory());
        placed = &deskewed;
      }
      fusion.fuse(*placed, prediction.probability, prediction.labels, report.moving_threshold);
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!report.fused_both_directions)
      for (const Label l : prediction.labels) report.moving_points += label::isMoving(l) ? 1 : 0;
    // Stored at once, so that a pass backwards cancelled halfway leaves labels fused forwards.
    project.storeLabels(report.label_set_id, i, prediction.labels);
    project.storeFlags(report.label_set_id, i, prediction.probability);
    ++report.scans;
    context.report("infer", i + 1, sequence.size());
  }
  if (report.fused_both_directions)
    seconds += fuseBackwards(project, report, sequence, std::move(own), params, context);
  report.network_seconds_per_scan =
      report.scans ? seconds / static_cast<double>(report.scans) : 0.0;
  return report;
}

}  // namespace dynalabel::pipeline
