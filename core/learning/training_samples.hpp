#pragma once
// The scans a training learns from and validates on, as network inputs held in memory: each
// scan's input is built once, normalized by the training's statistics and kept in half
// precision.
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/jobs/job.hpp"
#include "core/learning/network_input.hpp"
#include "core/learning/trainer.hpp"

namespace dynalabel::learning {

/// Kept compact in memory: half-precision channels, int8 targets (-1 ignored).
struct Sample {
  torch::Tensor image, mask, target;  ///< [channels,H,W] half, [1,H,W] half, [H,W] int8
  /// Validation only: the points eval's protocol scores, as their pixels and whether they move.
  std::vector<std::int32_t> scored_pixels;
  std::vector<std::uint8_t> scored_moving;
  /// With TrainConfig::validation_knn: the voters in the k-NN vote (knnVoters) of scored point k
  /// are scored_voters[scored_voters_from[k] .. scored_voters_from[k + 1]); both are empty
  /// without the vote.
  std::vector<std::int32_t> scored_voters;
  std::vector<std::uint32_t> scored_voters_from;
  std::size_t set = 0;  ///< the index of its set in ScanSource::set_names (0 without sets)
  bool hasVoters() const { return !scored_voters_from.empty(); }
  /// Appends the next scored point's voters (call once per scored point, in order).
  void addVoters(const std::int32_t* voters, int count);
  torch::Tensor floatImage() const { return image.to(torch::kFloat); }
  torch::Tensor floatMask() const { return mask.to(torch::kFloat); }
};

/// Builds the network inputs of a source's scans (raw channels; normalized later); validation
/// scans also keep the points eval's protocol scores.
std::vector<Sample> loadSamples(const ScanSource& source, const TrainConfig& config,
                                bool validation, const evaluation::EvalOptions& eval,
                                const jobs::JobContext& context, const std::string& stage);

/// Normalizes each channel by `n` (masked pixels stay 0) and stores the result in half precision.
void normalize(std::vector<Sample>& samples, const Normalization& n);

}  // namespace dynalabel::learning
