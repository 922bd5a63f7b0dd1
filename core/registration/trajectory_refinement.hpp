#pragma once
// Makes given sensor poses locally consistent with the scans: consecutive scans are aligned by
// point-to-plane ICP, and a pose graph keeps those relative motions tightly while the given poses
// hold the trajectory globally (loops stay closed). Recorded poses are often good globally but
// off by centimetres to decimetres from scan to scan, which the labeler's 0.3 m voxels feel.
#include <optional>
#include <string>

#include "core/geometry/trajectory.hpp"
#include "core/jobs/job.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::registration {

struct RefinementOptions {
  float source_voxel_m = 0.5f;
  float target_voxel_m = 0.2f;
  float min_range_m = 2.0f;
  float max_range_m = 40.0f;
  double edge_translation_sigma_m = 0.02;  ///< ICP between consecutive scans
  double edge_rotation_sigma_deg = 0.1;
  double prior_translation_sigma_m = 1.0;  ///< the given poses
  double prior_rotation_sigma_deg = 2.0;
  double max_correction_m = 1.0;  ///< an ICP result farther from the given motion is not trusted
  double min_conditioning =
      0.02;  ///< ICP in a degenerate scene (one wall, a corridor) is not trusted
  double auto_threshold_m = 0.05;  ///< auto mode refines when sampled corrections exceed this
  int auto_samples = 8;
};

struct RefinementReport {
  std::size_t pairs_checked = 0;
  double median_correction_m = 0.0;  ///< ICP vs given relative motion, per scan pair
  double max_correction_m = 0.0;
  bool refined = false;
  std::string summary() const;
};

/// ICP correction of the given relative motion between scans i-1 and i (translation, metres).
double relativeCorrection(const Sequence& sequence, std::size_t i,
                          const RefinementOptions& options);

/// Refined poses at the scan stamps (the sequence's own trajectory is the prior).
Trajectory refineTrajectory(const Sequence& sequence, const RefinementOptions& options,
                            RefinementReport& report, const jobs::JobContext& context = {});

/// Checks a few scan pairs; refines only when the given poses disagree with the scans
/// (nullopt: the given trajectory is consistent, keep it).
std::optional<Trajectory> refineTrajectoryIfInconsistent(const Sequence& sequence,
                                                         const RefinementOptions& options,
                                                         RefinementReport& report,
                                                         const jobs::JobContext& context = {});

/// True for the modes a user chooses from: "auto", "always" and "never".
bool isRefinementMode(const std::string& mode);
/// Throws Error naming the modes unless `mode` is one of them.
void checkRefinementMode(const std::string& mode);

/// "always": refineTrajectory; "auto": refineTrajectoryIfInconsistent; "never": nullopt, nothing
/// checked. A sequence of fewer than two scans is kept as it is. Throws Error on another mode.
std::optional<Trajectory> refineTrajectoryInMode(const Sequence& sequence, const std::string& mode,
                                                 RefinementReport& report,
                                                 const jobs::JobContext& context = {});

}  // namespace dynalabel::registration
