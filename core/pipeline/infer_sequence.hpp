#pragma once
// Runs a trained 3D-MiniNet over a sequence of a project into a new 'model' label set, with the
// per-point moving probabilities stored beside the labels (uncertainty in the GUI).
#include <string>

#include "core/jobs/job.hpp"
#include "core/learning/predictor_options.hpp"

namespace dynalabel {
class Sequence;
}
namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

struct InferenceOptions {
  learning::PredictorOptions predictor;
  /// For a model that compares scans, the poses its residuals are taken along (see
  /// residual_poses.hpp): "always" refined by ICP, "auto" refined where a few scan pairs disagree
  /// with them by > 5 cm, "never" as they are.
  std::string refine_poses = "always";
  /// Fuses each point's probability with its place's in the scans before (temporal_fusion.hpp)
  /// where the sequence has poses; a sequence without them is labelled scan by scan.
  bool temporal_fusion = true;
  /// With the fusion, fuses in both directions: a second pass from the last scan back combines
  /// each point's past with its future (a forward-backward smoother; the network runs once per
  /// scan, its probabilities are kept, one byte per point, for the second pass).
  bool fuse_both_directions = true;
};

struct InferenceReport {
  std::int64_t label_set_id = 0;
  std::int64_t model_id = 0;
  std::size_t scans = 0;
  std::size_t moving_points = 0;
  float moving_threshold = 0.5f;          ///< the operating point the labels were decided at
  double network_seconds_per_scan = 0.0;  ///< the network and its pre/post-processing
  bool poses_refined = false;
  bool temporally_fused = false;  ///< InferenceOptions::temporal_fusion and the sequence has poses
  bool fused_both_directions = false;  ///< and InferenceOptions::fuse_both_directions
  std::string pose_summary;            ///< empty where the poses were not checked
};

/// Throws Error when the model does not fit the sequence's range image size, or compares scans
/// and the sequence has no poses, or on an unknown pose refinement (before any label set is
/// created).
InferenceReport inferSequence(store::Project& project, std::int64_t sequence_id,
                              const std::string& model_path, const InferenceOptions& options,
                              const std::string& author, const jobs::JobContext& context = {});

/// The same on the sequence already opened from the project's sequence `sequence_id` (a caller
/// that looked at it to choose the model does not read it twice).
InferenceReport inferSequence(store::Project& project, std::int64_t sequence_id,
                              const Sequence& sequence, const std::string& model_path,
                              const InferenceOptions& options, const std::string& author,
                              const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
