#include "core/pipeline/train_model.hpp"

#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/pipeline/job_row.hpp"
#include "core/pipeline/residual_poses.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/sequence.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {
namespace {

struct ScanRef {
  std::string path;
  std::int64_t set;
  std::size_t scan;
};

/// A sequence opened for training, with the poses and the residuals of its scans.
struct OpenSequence {
  std::unique_ptr<Sequence> sequence;
  std::unique_ptr<ResidualPoses> poses;
  std::unique_ptr<SequenceResiduals> residuals;
};

}  // namespace

learning::ScanSource labelSetScans(store::Project& project, const std::vector<std::int64_t>& sets,
                                   std::size_t limit, const std::vector<int>& residual_offsets,
                                   const PoseNoise& pose_noise, const std::string& refine_poses) {
  std::vector<ScanRef> refs;
  learning::ScanSource source;
  for (auto set : sets) {
    const auto sequence = project.sequence(project.labelSet(set).sequence_id);
    for (std::size_t i = 0; i < sequence.scans; ++i) refs.push_back({sequence.path, set, i});
  }
  if (limit > 0 && refs.size() > limit) {
    // Evenly spread over the sets, not the first scans of the first one.
    std::vector<ScanRef> picked;
    for (std::size_t k = 0; k < limit; ++k) picked.push_back(refs[k * refs.size() / limit]);
    refs = picked;
  }
  // Sequences are opened once, on first use (a sequence without the poses the residuals need
  // fails then); the range image size is the sensor's.
  auto open = std::make_shared<std::map<std::string, OpenSequence>>();
  auto opened = [open, residual_offsets, pose_noise,
                 refine_poses](const std::string& path) -> OpenSequence& {
    OpenSequence& o = (*open)[path];
    if (!o.sequence) {
      o.sequence = openSequence(path);
      o.poses = std::make_unique<ResidualPoses>(*o.sequence, residual_offsets, refine_poses);
      o.residuals =
          std::make_unique<SequenceResiduals>(o.poses->sequence(), residual_offsets, pose_noise);
    }
    return o;
  };
  if (!refs.empty()) {
    const Sequence& first = *opened(refs.front().path).sequence;
    source.rows = first.sensor().rings;
    source.columns = first.sensor().columns;
  }
  source.size = refs.size();
  source.read = [&project, refs, opened](std::size_t k) -> std::optional<learning::LabelledScan> {
    const ScanRef& ref = refs.at(k);
    auto labels = project.loadLabels(ref.set, ref.scan);
    if (!labels) return std::nullopt;
    OpenSequence& o = opened(ref.path);
    Scan scan = o.poses->sequence().readScan(ref.scan);
    RangeResiduals residuals = o.residuals->of(ref.scan, scan);
    return learning::LabelledScan{std::move(scan), std::move(*labels), std::move(residuals)};
  };
  return source;
}

learning::TrainReport trainFromProject(store::Project& project,
                                       const std::vector<std::int64_t>& train_sets,
                                       const std::vector<std::int64_t>& val_sets,
                                       const learning::TrainConfig& config,
                                       const std::string& out_model,
                                       const jobs::JobContext& context) {
  if (train_sets.empty()) fail("choose at least one label set to train on");
  const PoseNoise pose_noise{config.residual_pose_noise_m, config.residual_pose_noise_deg,
                             config.seed};
  if (pose_noise.any() && config.residual_offsets.empty())
    fail(
        "pose noise varies the residuals against earlier scans: compare scans with residual "
        "offsets (--residual-scans) to use it");
  registration::checkRefinementMode(config.residual_refine_poses);  // before the job row
  const auto job = project.createJob("train", config.toJson().dump());
  project.updateJob(job, "running", 0.0, "");
  try {
    const auto report = learning::trainModel(
        labelSetScans(project, train_sets, config.max_train_scans, config.residual_offsets,
                      pose_noise, config.residual_refine_poses),
        labelSetScans(project, val_sets, 0, config.residual_offsets, {},
                      config.residual_refine_poses),
        config, out_model, nlohmann::json({{"train_sets", train_sets}, {"val_sets", val_sets}}),
        context);
    project.registerModel(out_model, learning::toString(config.variant), report.model_training);
    project.updateJob(job, "done", 1.0, "");
    return report;
  } catch (const std::exception& e) {
    endJobWith(project, job, e);
    throw;
  }
}

}  // namespace dynalabel::pipeline
