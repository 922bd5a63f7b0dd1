#pragma once
// Validation by eval's protocol during a training: the pooled confusion of the moving class over
// the validation scans' scored points, at one threshold or many, and the threshold a model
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

/// Pooled confusion of the moving class over the validation scans' scored points, at each of
/// `thresholds` (see staticUpTo); with `mirror_average` (the samples' normalization) each scan is
/// also seen mirrored, as PredictorOptions::flip_average labels it (see moving_probability.hpp).
std::vector<evaluation::Confusion> validate(MiniNet3D& net, const std::vector<Sample>& samples,
                                            const std::array<float, 2>& class_weights,
                                            const std::vector<float>& thresholds,
                                            const Normalization* mirror_average = nullptr);

/// The threshold of 0.20, 0.25, ... 0.80 whose validation IoU is highest; of equals, the one
/// nearest `usual` (the threshold the run validated its epochs at); `mirror_average` as validate's.
std::pair<float, ValidationScore> bestThreshold(MiniNet3D& net, const std::vector<Sample>& val,
                                                const std::array<float, 2>& class_weights,
                                                float usual,
                                                const Normalization* mirror_average = nullptr);

}  // namespace dynalabel::learning
