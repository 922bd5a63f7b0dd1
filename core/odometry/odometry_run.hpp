#pragma once
// Runs (dynamic-object-aware) LOAM over a sequence as a job: reads scans and their labels
// ahead on a worker thread, extracts features there, and reports progress; the result is the
// trajectory, per-scan statistics and optionally the map for display.
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry/trajectory.hpp"
#include "core/jobs/job.hpp"
#include "core/odometry/loam.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::odometry {

/// Labels of scan i (nullopt: the scan has none, it is treated as all static).
using LabelLookup = std::function<std::optional<Labels>(std::size_t scan)>;

struct OdometryOptions {
  LoamConfig loam;
  /// Start at the sequence's first pose (when it has poses), so estimates overlay the ground
  /// truth; relative errors do not depend on it.
  bool start_at_first_pose = true;
  bool keep_map = false;  ///< keep the map and the discarded dynamic points
  int threads = 1;        ///< 1: read and extract features on a second thread; 0: all inline
  /// 1: online LOAM, each sweep undistorted at the velocity of the interval before it. N > 1:
  /// the recorded sequence is run N times, each pass undistorting every sweep with the motion
  /// the pass before estimated over that very sweep (a hand-held gait changes velocity within
  /// a tenth of a second, so the interval before is a poor guess).
  int deskew_passes = 1;
};

struct OdometryRun {
  Trajectory trajectory;
  std::vector<LoamStep> steps;
  bool dynamic_aware = false;
  int deskew_passes = 1;
  std::size_t scans_without_labels = 0;
  double seconds = 0.0;           ///< wall time of the whole run
  double odometry_seconds = 0.0;  ///< feature extraction + matching + mapping, all passes summed
  std::vector<Eigen::Vector3f> map_points;        ///< with keep_map
  std::vector<Eigen::Vector3f> discarded_points;  ///< with keep_map (dynamic-aware only)

  double odometrySecondsPerScan() const;
  /// Mean and max of the scan-to-map corrections (the low-frequency jumps), in metres.
  double meanCorrection() const;
  double maxCorrection() const;
};

/// `labels` empty: standard LOAM; otherwise dynamic-object-aware LOAM with those labels.
OdometryRun runOdometry(const Sequence& sequence, const LabelLookup& labels,
                        const OdometryOptions& options, const jobs::JobContext& context = {});

/// Summary for --json and the GUI (no per-scan arrays).
nlohmann::json toJson(const OdometryRun& run);

}  // namespace dynalabel::odometry
