#pragma once
// Training 3D-MiniNet on labelled scans, as in the paper: cross entropy with label smoothing,
// horizontal flips with p = 0.5, Adam, batch 3; crops of 64 x 512 pixels. The learning rate is
// 1e-3, not the paper's 3e-4: at the same budget it reached a validation IoU of 0.70 that 3e-4
// did not reach (scripts/sweep-training measures crop, batch, rate and warm-up). After each
// epoch the moving class is validated on held-out scans by eval's protocol (the points of a
// range window, pooled IoU); a checkpoint after each epoch makes an interrupted run resumable,
// ending with the weights it would have had (training_random_state.hpp). The learning rate falls
// along a cosine to a fraction of its start by the last epoch, so the last epoch's weights are
// not one noisy step of many; the weights of the last epochs can also be averaged. For short runs
// the batch normalizations' statistics can be averaged over fresh training crops before each
// validation.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/jobs/job.hpp"
#include "core/learning/intensity_encoding.hpp"
#include "core/learning/variant.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::learning {

struct ModelInfo;      // model_file.hpp
struct StartingModel;  // training_start.hpp

/// The earlier scans a model that compares scans is given when nobody says which (the GUI's
/// choice): the one before, for cars that move a metre per scan, and the third and fifth before,
/// for people who move a body's width in 0.3-0.5 s.
inline const std::vector<int> kComparedScanOffsets{1, 3, 5};

/// The intensity encoding of a fresh training (not fine-tuning) when TrainConfig::intensity is
/// unset: ranks work for any sensor's units, the right default for a user's own recordings.
inline constexpr IntensityEncoding kFreshTrainingIntensity = IntensityEncoding::ScanRank;

/// The residual form of a fresh training when TrainConfig::residual_form is unset, the comparing
/// starter's. The span alone leaves walls seen along a walk still (range_residual.hpp) but also
/// most of a slow walker's evidence: the starter recipe by it scored real KITTI clip 07 0.79,
/// 0.54, 0.18 with seeds 7-9. By both, its seeds learnt the walls and kept the clips (README).
inline constexpr ResidualForm kFreshTrainingResidualForm = ResidualForm::PixelAndSpan;

struct TrainConfig {
  Variant variant = Variant::Small;
  int epochs = 35;
  double learning_rate = 1e-3;
  /// Learning rate of the last epoch as a fraction of `learning_rate` (cosine in between);
  /// 1 keeps it constant.
  double final_learning_rate_fraction = 0.05;
  /// The learning rate rises linearly from near zero over this many epochs (fractions allowed)
  /// before the cosine takes over: Adam's first steps, with its moment estimates still empty,
  /// are large and may spoil a fresh or a fine-tuned network. 0: no warm-up.
  double warmup_epochs = 0.0;
  int batch = 3;
  int crop_columns = 512;
  int crops_per_scan = 1;  ///< crops drawn from each training scan per epoch
  double label_smoothing = 0.1;
  /// Weights classes by 1/sqrt(frequency) in the loss (moving points are a few per cent), as the
  /// 3D-MiniNet and RangeNet++ trainings do for rare classes.
  bool class_weighting = true;
  /// Weight of the Lovász-softmax loss (lovasz_loss.hpp, a surrogate of 1 - IoU) added to the
  /// cross-entropy, as LiDAR segmentation networks after 3D-MiniNet train; 0: cross-entropy
  /// alone, as the paper's.
  double lovasz_weight = 0.0;
  double flip_probability = 0.5;
  /// How intensity is fed (see IntensityEncoding). Unset: as the starting model was fed it when
  /// fine-tuning (a starter trained on simulated scans feeds none), else kFreshTrainingIntensity.
  /// Fine-tuning refuses another encoding than the starting model's.
  std::optional<IntensityEncoding> intensity;
  /// Each scan is compared with the scans this many before it, one range residual channel each
  /// (see range_residual.hpp); empty: the network sees each scan alone, as the paper's does.
  /// The scan sources must supply the residuals; fine-tuning must use the starting model's.
  std::vector<int> residual_offsets;
  /// How the residuals compare (see ResidualForm). Unset: the starting model's when fine-tuning,
  /// else kFreshTrainingResidualForm; fine-tuning refuses another form than the starting model's.
  std::optional<ResidualForm> residual_form;
  /// Augmentation for residual_offsets (see PoseNoise in range_residual.hpp): the training scans'
  /// residuals are taken as though the poses were off by this much (normal deviations per axis),
  /// as a real sequence's are; the validation scans' with the poses as they are. 0: exact poses.
  double residual_pose_noise_m = 0.0;
  double residual_pose_noise_deg = 0.0;
  /// The poses residual_offsets are taken along (auto, always or never; see
  /// core/pipeline/residual_poses.hpp). Auto refines them by ICP where a few scan pairs show them
  /// off by more than ICP's own error and keeps them otherwise: fine-tuned on a simulated street
  /// (exact poses) the comparing starter scored 0.852 / 0.853 (seeds 7 / 8) along them and
  /// 0.819 / 0.806 along ICP's, which adds its centimetre; on the real clips, whose poses ICP
  /// moves by about a centimetre, refining gave 0.005 and 0.002 more.
  std::string residual_refine_poses = "auto";
  // Augmentations beyond the paper's flips, for sensors and scenes the training sets do not
  // vary: each crop is drawn with the sensor up to `height_jitter_m` higher or lower, the scene
  // scaled by up to `scale_jitter` (a fraction), and up to `pixel_dropout` of its pixels emptied.
  double height_jitter_m = 0.3;
  /// The height jitter re-projects each crop as the moved sensor sees it (sensor_height_view.hpp:
  /// points change rows by their new elevation) instead of only moving every z.
  bool height_jitter_reprojects = false;
  double scale_jitter = 0.1;
  double pixel_dropout = 0.1;
  /// After each epoch, before it is validated and saved, the batch normalizations' statistics are
  /// averaged over this many fresh training crops (see batchnorm_statistics.hpp) instead of being
  /// the last few batches' moving average. 0: the moving average, as libtorch keeps it. Measured:
  /// it helps runs of a few dozen steps (a moving average that still remembers its start); over
  /// the starter recipe's 28 epochs of 300 steps the models scored 0.00-0.03 lower with it.
  int batchnorm_crops = 0;
  /// The model written is the mean of the weights after each of the last this many epochs (see
  /// weight_average.hpp), its batch normalizations' statistics recomputed over an epoch's worth of
  /// fresh crops; 0: the last epoch's weights. Measured over the starter recipe (7 of 28): the
  /// mean validated in the middle of its epochs, not above them, and scored within 0.015 of the
  /// last epoch's weights on held-out sequences.
  int average_last_epochs = 0;
  /// The model written holds the weights of the epoch that validated best (of equals, the later)
  /// instead of the last epoch's, its threshold chosen for them (see best_epoch.hpp). Needs
  /// validation scans; not with average_last_epochs.
  bool keep_best_epoch = false;
  int threads = 0;  ///< 0: all cores
  std::uint64_t seed = 1;
  bool resume = true;               ///< continue from `<model>.checkpoint` when it matches
  std::size_t max_train_scans = 0;  ///< 0: every labelled scan of the training sets
  /// A model file whose weights and input normalization start the training (fine-tuning, e.g.
  /// on a new location's labels); empty: random initial weights. Its variant must match.
  std::string init_from;
  /// Validation counts the points of this range window, as `eval` does (DOALS: 0.5-20 m).
  double val_min_range_m = 0.5, val_max_range_m = 20.0;
  /// Validation labels the scans as `infer` does by default, the network's labels followed by
  /// the k-NN vote (knn_vote.hpp): the epochs' IoU is that of infer's labels, and the model's
  /// threshold is chosen for them. false: the network's labels alone, as `infer --no-knn`.
  bool validation_knn = true;
  nlohmann::json toJson() const;
};

/// The moving class on the validation scans, pooled over their points in the range window.
struct ValidationScore {
  double iou = 0.0, precision = 0.0, recall = 0.0;
};

struct EpochReport {
  int epoch = 0;
  double train_loss = 0.0;
  ValidationScore val;
  /// The same on each validation set alone (ScanSource::set_names), with two sets or more.
  std::vector<ValidationScore> val_by_set;
  double seconds = 0.0;          ///< this epoch, validation included
  double elapsed_seconds = 0.0;  ///< since the run started (loading included): the learning curve
};

/// The model of averaged weights, validated like an epoch.
struct AverageReport {
  int epochs = 0;  ///< 0: no average was taken
  ValidationScore val;
};

/// The epoch whose weights were written (TrainConfig::keep_best_epoch), validated like an epoch.
struct BestEpochReport {
  int epoch = 0;  ///< 0: the last epoch's weights were written
  ValidationScore val;
};

/// A validation set on its own, at the written model's threshold: one set can dominate the
/// pooled score, and a model chosen by it may not carry over to the others.
struct ValidationSetReport {
  std::string name;
  std::size_t scans = 0;  ///< its labelled scans
  ValidationScore val;
};

/// The progress stage reported once per epoch, its message the epoch's summary.
inline constexpr const char* kEpochStage = "epoch done";

struct TrainReport {
  std::vector<EpochReport> epochs;  ///< all of them, also those before a resume
  std::int64_t parameters = 0;
  std::size_t train_scans = 0, val_scans = 0;
  double seconds = 0.0;
  int resumed_from_epoch = 0;
  double trivial_val_iou = 0.0;  ///< IoU of predicting "moving" everywhere (all-static scores 0)
  IntensityEncoding intensity = IntensityEncoding::ScanRank;  ///< as the training fed it
  ResidualForm residual_form = kFreshTrainingResidualForm;    ///< as its residuals compared
  AverageReport average;       ///< what was written when weights were averaged
  BestEpochReport best_epoch;  ///< what was written when the best epoch was kept
  /// The written model's operating point (see ModelInfo::moving_threshold): of thresholdGrid()
  /// (validation.hpp) the one its validation scans score best at (with none: the starting model's,
  /// or 0.5), and their score there.
  float moving_threshold = 0.5f;
  ValidationScore threshold_val;
  /// Each validation set's score there (those ScanSource::set_names names).
  std::vector<ValidationSetReport> val_set_scores;
  /// The same with the validation scans averaged with their mirror images (see
  /// ModelInfo::flip_average_threshold); without validation scans the starting model's, or the
  /// plain one, and no score.
  float flip_average_threshold = 0.5f;
  ValidationScore flip_average_threshold_val;
  std::string model_training;  ///< what the model file records of its training (JSON)
};

/// A scan and its labels to learn from or validate on, with its residuals against the earlier
/// scans of TrainConfig::residual_offsets (none when it has no offsets).
struct LabelledScan {
  Scan scan;
  Labels labels;
  RangeResiduals residuals;
};

/// Scans read one at a time while their network inputs are built (only those stay in memory).
struct ScanSource {
  std::size_t size = 0;
  int rows = 64, columns = 2048;  ///< the range image of the sensor
  /// Scan k of `size`; nullopt skips it (no labels).
  std::function<std::optional<LabelledScan>(std::size_t k)> read;
  /// How its scans' residuals were taken; the training checks it is the form it trains with
  /// (unset: a fresh training's).
  ResidualForm residual_form = kFreshTrainingResidualForm;
  /// The sets its scans come from, for validation scores per set: their names, and of each scan
  /// k the index of its set in set_names (both empty: one set, scored only as the whole).
  std::vector<std::string> set_names;
  std::vector<std::size_t> set_of;
};

/// One object per epoch: epoch, train_loss, val_iou, val_precision, val_recall, seconds,
/// elapsed_seconds, and with scores per validation set val_by_set (val_iou, val_precision,
/// val_recall of each).
nlohmann::json epochsToJson(const std::vector<EpochReport>& epochs);

/// One epoch of epochsToJson read back (a checkpoint's history); a field written as null (a NaN,
/// as a loss that diverged) reads as NaN, a missing one as 0.
EpochReport epochFromJson(const nlohmann::json& epoch);

/// epochs, val_iou, val_precision, val_recall.
nlohmann::json averageToJson(const AverageReport& average);
/// {"epoch", "val_iou", "val_precision", "val_recall"}.
nlohmann::json bestEpochToJson(const BestEpochReport& best);

/// One object per validation set: name, scans, val_iou, val_precision, val_recall.
nlohmann::json validationSetsToJson(const std::vector<ValidationSetReport>& sets);

/// value (the moving threshold), and with validation val_iou, val_precision, val_recall there and
/// flip_average: the same for the mirror average.
nlohmann::json thresholdToJson(const TrainReport& report);

/// The learning rate of `epoch` (1-based) of `config.epochs`: cosine from `learning_rate` down to
/// `learning_rate * final_learning_rate_fraction` at the last epoch.
double learningRateAt(const TrainConfig& config, int epoch);

/// The learning rate of optimizer step `step` (0-based) of `steps_per_epoch` in `epoch`: that of
/// the epoch, scaled down linearly during the first `config.warmup_epochs`.
double learningRateAt(const TrainConfig& config, int epoch, std::size_t step,
                      std::size_t steps_per_epoch);

/// Trains on `train`, validates on `val` (may be empty) and writes the model to `out_model`;
/// `provenance` (where the scans came from) is recorded in the model file beside the settings.
/// Reads the starting model (init_from) by readStartingModel, which refuses one it cannot
/// continue; the sources' residuals must be taken by the form settledConfig settles on.
TrainReport trainModel(const ScanSource& train, const ScanSource& val, const TrainConfig& config,
                       const std::string& out_model, const nlohmann::json& provenance,
                       const jobs::JobContext& context = {});

/// The same with the starting model already read from `config.init_from` (null for a fresh
/// training), for callers that needed its settings before they read the scans. Its network is
/// trained further in place.
TrainReport trainModel(const ScanSource& train, const ScanSource& val, const TrainConfig& config,
                       const StartingModel* starting, const std::string& out_model,
                       const nlohmann::json& provenance, const jobs::JobContext& context = {});

}  // namespace dynalabel::learning
