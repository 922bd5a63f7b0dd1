#pragma once
// The poses a model's range residuals are taken along (training and inference alike). The
// residuals compare scans pixel by pixel, so they feel the centimetres and tenths of a degree a
// real drive's recorded poses are off by from scan to scan: on the real KITTI clips, refining
// them by ICP first raised the comparing starter's IoU from 0.485 to 0.518 and 0.384 to 0.466.
#include <memory>
#include <string>
#include <vector>

#include "core/jobs/job.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/sequence.hpp"
#include "core/scan/sequence_with_trajectory.hpp"

namespace dynalabel::pipeline {

class ResidualPoses {
 public:
  /// Refines `given`'s poses in `refine_poses` mode (auto, always or never; see
  /// refineTrajectoryInMode) when the model compares scans (`offsets` not empty) and the sequence
  /// has poses; otherwise checks nothing. Keeps a reference to `given`.
  ResidualPoses(const Sequence& given, const std::vector<int>& offsets,
                const std::string& refine_poses, const jobs::JobContext& context = {});

  /// `given`, or `given` seen with the refined poses.
  const Sequence& sequence() const;
  bool refined() const { return refined_ != nullptr; }
  /// What the check found; empty where the poses were not checked.
  const std::string& summary() const { return summary_; }

 private:
  const Sequence& given_;
  std::unique_ptr<SequenceWithTrajectory> refined_;
  std::string summary_;
};

}  // namespace dynalabel::pipeline
