#pragma once
// Validation by eval's protocol during a training: the pooled confusion of the moving class over
// the validation scans' scored points, labelled as inference labels them (with the k-NN vote
// where the samples carry their voters), at one threshold or many, and the threshold a model
// decides at.
#include <array>
#include <utility>
#include <vector>

#include "core/evaluation/segmentation_metrics.hpp"
#include "core/learning/mininet.hpp"
#include "core/learning/trainer.hpp"
#include "core/learning/training_samples.hpp"

namespace dynalabel::learning {

ValidationScore scoreOf(const evaluation::Confusion& c);

/// Pooled confusions of the moving class over the validation scans' scored points, one per
/// threshold asked for (see staticUpTo).
struct ThresholdConfusions {
  std::vector<evaluation::Confusion> plain;
  /// plain split by the samples' sets (Sample::set): [set][threshold], as many sets as the
  /// largest set index + 1.
  std::vector<std::vector<evaluation::Confusion>> plain_by_set;
  /// Each scan also seen mirrored and the two averaged, as PredictorOptions::flip_average labels
  /// it (see moving_probability.hpp); empty unless asked for.
  std::vector<evaluation::Confusion> mirror_averaged;
};

/// The confusions at each of `thresholds`; with `mirror_average` (the samples' normalization)
/// also those of the mirror average, from the same plain forward passes.
ThresholdConfusions validate(MiniNet3D& net, const std::vector<Sample>& samples,
                             const std::array<float, 2>& class_weights,
                             const std::vector<float>& thresholds,
                             const Normalization* mirror_average = nullptr);

/// Of each of `sets` sets, the score at threshold `t` of `confusions`; a set without a scored
/// point scores 0, not the perfect score of an empty confusion.
std::vector<ValidationScore> scoresBySet(const ThresholdConfusions& confusions, std::size_t t,
                                         std::size_t sets);

/// The thresholds a training chooses its model's operating point from: 0.05, 0.10, ... 0.95.
/// Wide, because the loss moves the probabilities: with the Lovász term fine-tunings chose the
/// lowest of a grid that began at 0.20.
std::vector<float> thresholdGrid();

/// Of `thresholds`, the one whose confusion (`confusions`, one each) has the highest IoU; of
/// equals, the one nearest `usual` (the threshold the run validated its epochs at).
std::pair<float, ValidationScore> bestThreshold(
    const std::vector<float>& thresholds, const std::vector<evaluation::Confusion>& confusions,
    float usual);

}  // namespace dynalabel::learning
