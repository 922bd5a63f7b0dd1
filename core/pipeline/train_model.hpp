#pragma once
// Training 3D-MiniNet on label sets of a project (`dynalabel-cli train`, the GUI's training
// dialog): the sets' scans are read from their sequences, the model is written and registered in
// the project, and a job row says how the run ended.
#include <cstdint>
#include <string>
#include <vector>

#include "core/jobs/job.hpp"
#include "core/learning/trainer.hpp"
#include "core/scan/range_residual.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

/// The labelled scans of `sets`, at most `limit` of them (0: all) spread evenly over the sets,
/// each with its residuals against the scans `residual_offsets` before it in its sequence (taken
/// along the poses refined in `refine_poses` mode, see residual_poses.hpp, with `pose_noise`).
learning::ScanSource labelSetScans(store::Project& project, const std::vector<std::int64_t>& sets,
                                   std::size_t limit, const std::vector<int>& residual_offsets = {},
                                   const PoseNoise& pose_noise = {},
                                   const std::string& refine_poses = "never");

learning::TrainReport trainFromProject(store::Project& project,
                                       const std::vector<std::int64_t>& train_sets,
                                       const std::vector<std::int64_t>& val_sets,
                                       const learning::TrainConfig& config,
                                       const std::string& out_model,
                                       const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
