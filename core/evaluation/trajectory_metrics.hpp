#pragma once
// Odometry accuracy against ground truth: KITTI-style relative errors over segments measured
// along the ground-truth path, the absolute trajectory error after a rigid Umeyama alignment,
// and the per-scan step errors that show the jumps where scan-to-map matching corrects drift.
#include <cstdint>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry/trajectory.hpp"

namespace dynalabel::evaluation {

/// The paper's segment lengths (DOALS, walking speed) and KITTI's.
std::vector<double> paperSegmentLengths();
std::vector<double> kittiSegmentLengths();

struct TrajectoryEvalOptions {
  std::vector<double> segment_lengths_m = paperSegmentLengths();
  std::size_t start_step = 1;  ///< a segment starts at every start_step-th pose (KITTI: 10)
  /// Pair poses by position in the files instead of by stamp (KITTI files carry no stamps).
  bool match_by_index = false;
  /// Scans where scan-to-map ran (every n-th, LOAM: 10); 0: no jump statistics.
  std::size_t mapping_period = 10;
};

struct SegmentErrors {
  double length_m = 0.0;
  std::size_t segments = 0;
  double translation_percent = 0.0;  ///< mean |t_err| / length * 100
  double rotation_deg_per_m = 0.0;   ///< mean angle(R_err) / length
};

struct TrajectoryErrors {
  std::size_t matched_poses = 0;
  double path_length_m = 0.0;  ///< of the ground truth
  std::vector<SegmentErrors> segments;
  /// Averages over the segment lengths that had segments (the paper's "over all segments").
  double mean_translation_percent = 0.0;
  double mean_rotation_deg_per_m = 0.0;
  double ate_rmse_m = 0.0, ate_mean_m = 0.0, ate_max_m = 0.0;
  /// Translation error of each scan-to-scan step, at mapping scans (the jumps) and elsewhere.
  double mapping_step_error_mean_m = 0.0;
  double other_step_error_mean_m = 0.0;
};

/// Poses of both trajectories at the same instants: by index, or the ground truth
/// interpolated at each estimated stamp (estimates outside the ground truth are skipped).
struct AssociatedPoses {
  std::vector<Pose> estimate, truth;
};
AssociatedPoses associate(const Trajectory& estimate, const Trajectory& truth, bool by_index);

/// World_truth <- world_estimate minimising the squared position differences (no scale).
Pose alignRigid(const std::vector<Pose>& estimate, const std::vector<Pose>& truth);

TrajectoryErrors evaluateTrajectory(const Trajectory& estimate, const Trajectory& truth,
                                    const TrajectoryEvalOptions& options = {});
/// Same, on poses already paired (truth[i] belongs with estimate[i]).
TrajectoryErrors evaluatePoses(const std::vector<Pose>& estimate, const std::vector<Pose>& truth,
                               const TrajectoryEvalOptions& options = {});

nlohmann::json toJson(const TrajectoryErrors& errors);

}  // namespace dynalabel::evaluation
