#pragma once
// Training 3D-MiniNet on label sets of a project, as in the paper: cross entropy with label
// smoothing, horizontal flips with p = 0.5, Adam at 3e-4, batch 3; crops of 64 x 512 pixels.
// Validation IoU of the moving class on held-out sets after each epoch; a checkpoint after each
// epoch makes an interrupted run resumable. The learning rate falls along a cosine to a fraction
// of its start by the last epoch, so the last epoch's weights are not one noisy step of many.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/jobs/job.hpp"
#include "core/learning/variant.hpp"

namespace dynalabel::store {
class Project;
}

namespace dynalabel::learning {

struct TrainConfig {
  Variant variant = Variant::Small;
  int epochs = 35;
  double learning_rate = 3e-4;
  /// Learning rate of the last epoch as a fraction of `learning_rate` (cosine in between);
  /// 1 keeps it constant.
  double final_learning_rate_fraction = 0.05;
  int batch = 3;
  int crop_columns = 512;
  int crops_per_scan = 1;  ///< crops drawn from each training scan per epoch
  double label_smoothing = 0.1;
  /// Weights classes by 1/sqrt(frequency) in the loss (moving points are a few per cent), as the
  /// 3D-MiniNet and RangeNet++ trainings do for rare classes.
  bool class_weighting = true;
  double flip_probability = 0.5;
  int threads = 0;  ///< 0: all cores
  std::uint64_t seed = 1;
  bool resume = true;               ///< continue from `<model>.checkpoint` when it matches
  std::size_t max_train_scans = 0;  ///< 0: every labelled scan of the training sets
  /// A model file whose weights and input normalization start the training (fine-tuning, e.g.
  /// on a new location's labels); empty: random initial weights. Its variant must match.
  std::string init_from;
  nlohmann::json toJson() const;
};

struct EpochReport {
  int epoch = 0;
  double train_loss = 0.0;
  double val_iou = 0.0;  ///< pooled over the validation pixels
  double val_precision = 0.0, val_recall = 0.0;
  double seconds = 0.0;
};

struct TrainReport {
  std::vector<EpochReport> epochs;  ///< all of them, also those before a resume
  std::int64_t parameters = 0;
  std::size_t train_scans = 0, val_scans = 0;
  double seconds = 0.0;
  int resumed_from_epoch = 0;
  double trivial_val_iou = 0.0;  ///< IoU of predicting "moving" everywhere (all-static scores 0)
};

/// One object per epoch: epoch, train_loss, val_iou, val_precision, val_recall, seconds.
nlohmann::json epochsToJson(const std::vector<EpochReport>& epochs);

/// The learning rate of `epoch` (1-based) of `config.epochs`: cosine from `learning_rate` down to
/// `learning_rate * final_learning_rate_fraction` at the last epoch.
double learningRateAt(const TrainConfig& config, int epoch);

/// Trains on `train_sets` (label set ids of the project), validates on `val_sets`, writes the
/// model to `out_model` and registers it in the project.
TrainReport trainModel(store::Project& project, const std::vector<std::int64_t>& train_sets,
                       const std::vector<std::int64_t>& val_sets, const TrainConfig& config,
                       const std::string& out_model, const jobs::JobContext& context = {});

}  // namespace dynalabel::learning
