#pragma once
// Training 3D-MiniNet on label sets of a project (`dynalabel-cli train`, the GUI's training
// dialog): the sets' scans are read from their sequences (a model that compares scans takes its
// residuals along poses refined once per sequence, see residual_poses.hpp), the model is written
// and registered in the project, and a job row says how the run ended.
#include <cstdint>
#include <string>
#include <vector>

#include "core/jobs/job.hpp"
#include "core/learning/trainer.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::pipeline {

learning::TrainReport trainFromProject(store::Project& project,
                                       const std::vector<std::int64_t>& train_sets,
                                       const std::vector<std::int64_t>& val_sets,
                                       const learning::TrainConfig& config,
                                       const std::string& out_model,
                                       const jobs::JobContext& context = {});

}  // namespace dynalabel::pipeline
