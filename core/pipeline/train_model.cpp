#include "core/pipeline/train_model.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/learning/training_start.hpp"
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
  std::size_t set_index;  ///< of the source's sets
};

/// A sequence in a few words: its location where the import named one, else its file or folder
/// name, with the dataset's folder for a SemanticKITTI sequence (".../crowd/sequences/00":
/// "crowd/00").
std::string describeSequence(const store::SequenceRecord& sequence) {
  if (!sequence.location.empty()) return sequence.location;
  std::filesystem::path path = std::filesystem::path(sequence.path).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  const std::filesystem::path folder = path.parent_path();
  if (folder.filename() == "sequences" && !folder.parent_path().filename().empty())
    return (folder.parent_path().filename() / path.filename()).string();
  return path.filename().string();
}

/// How a label set is named in scores per set: its id, its sequence and its own name (sets of
/// different sequences are often named alike).
std::string describeSet(const store::LabelSetRecord& set, const store::SequenceRecord& sequence) {
  return "set " + std::to_string(set.id) + " (" + describeSequence(sequence) + ": " + set.name +
         ")";
}

/// The sequences a training reads, each opened once on first use and its poses refined once
/// (the refinement's progress reported), for its training and validation sets alike: a sequence
/// that holds both is not refined twice.
class TrainingSequences {
 public:
  TrainingSequences(std::vector<int> residual_offsets, ResidualForm residual_form,
                    std::string refine_poses, jobs::JobContext context)
      : residual_offsets_(std::move(residual_offsets)),
        residual_form_(residual_form),
        refine_poses_(std::move(refine_poses)),
        context_(std::move(context)) {}

  /// The sequence at `path` with the poses its residuals are taken along (a sequence without
  /// the poses the residuals need fails later, when they are taken).
  const Sequence& open(const std::string& path) {
    Opened& o = opened_[path];
    if (!o.sequence) {
      o.sequence = openSequence(path);
      o.poses =
          std::make_unique<ResidualPoses>(*o.sequence, residual_offsets_, refine_poses_, context_);
    }
    return o.poses->sequence();
  }
  const std::vector<int>& residualOffsets() const { return residual_offsets_; }
  ResidualForm residualForm() const { return residual_form_; }

 private:
  struct Opened {
    std::unique_ptr<Sequence> sequence;
    std::unique_ptr<ResidualPoses> poses;
  };
  std::vector<int> residual_offsets_;
  ResidualForm residual_form_;
  std::string refine_poses_;
  jobs::JobContext context_;
  std::map<std::string, Opened> opened_;
};

/// The labelled scans of `sets`, at most `limit` of them (0: all) spread evenly over the sets,
/// each with its residuals against the scans before it in its sequence (along the poses of
/// `sequences`, with `pose_noise`).
learning::ScanSource labelSetScans(store::Project& project, const std::vector<std::int64_t>& sets,
                                   std::size_t limit,
                                   const std::shared_ptr<TrainingSequences>& sequences,
                                   const PoseNoise& pose_noise) {
  std::vector<ScanRef> refs;
  learning::ScanSource source;
  for (auto set : sets) {
    const auto record = project.labelSet(set);
    const auto sequence = project.sequence(record.sequence_id);
    for (std::size_t i = 0; i < sequence.scans; ++i)
      refs.push_back({sequence.path, set, i, source.set_names.size()});
    source.set_names.push_back(describeSet(record, sequence));
  }
  if (limit > 0 && refs.size() > limit) {
    // Evenly spread over the sets, not the first scans of the first one.
    std::vector<ScanRef> picked;
    for (std::size_t k = 0; k < limit; ++k) picked.push_back(refs[k * refs.size() / limit]);
    refs = picked;
  }
  // Residuals of this source's own (its pose noise), kept per sequence as they are taken in
  // order; the range image size is the sensor's.
  auto residuals = std::make_shared<std::map<std::string, std::unique_ptr<SequenceResiduals>>>();
  if (!refs.empty()) {
    const Sequence& first = sequences->open(refs.front().path);
    source.rows = first.sensor().rings;
    source.columns = first.sensor().columns;
  }
  source.size = refs.size();
  for (const ScanRef& ref : refs) source.set_of.push_back(ref.set_index);
  source.residual_form = sequences->residualForm();
  source.read = [&project, refs, sequences, residuals,
                 pose_noise](std::size_t k) -> std::optional<learning::LabelledScan> {
    const ScanRef& ref = refs.at(k);
    auto labels = project.loadLabels(ref.set, ref.scan);
    if (!labels) return std::nullopt;
    const Sequence& sequence = sequences->open(ref.path);
    auto& of = (*residuals)[ref.path];
    if (!of)
      of = std::make_unique<SequenceResiduals>(sequence, sequences->residualOffsets(),
                                               sequences->residualForm(), pose_noise);
    Scan scan = sequence.readScan(ref.scan);
    RangeResiduals scan_residuals = of->of(ref.scan, scan);
    return learning::LabelledScan{std::move(scan), std::move(*labels), std::move(scan_residuals)};
  };
  return source;
}

}  // namespace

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
    // The starting model settles the form the scans are compared by before any is read.
    const std::optional<learning::StartingModel> starting = learning::readStartingModel(config);
    const learning::StartingModel* start = starting ? &*starting : nullptr;
    const ResidualForm form =
        *learning::settledConfig(config, start ? &start->info : nullptr).residual_form;
    const auto sequences = std::make_shared<TrainingSequences>(
        config.residual_offsets, form, config.residual_refine_poses, context);
    const auto report = learning::trainModel(
        labelSetScans(project, train_sets, config.max_train_scans, sequences, pose_noise),
        labelSetScans(project, val_sets, 0, sequences, {}), config, start, out_model,
        nlohmann::json({{"train_sets", train_sets}, {"val_sets", val_sets}}), context);
    project.registerModel(out_model, learning::toString(config.variant), report.model_training);
    project.updateJob(job, "done", 1.0, "");
    return report;
  } catch (const std::exception& e) {
    endJobWith(project, job, e);
    throw;
  }
}

}  // namespace dynalabel::pipeline
