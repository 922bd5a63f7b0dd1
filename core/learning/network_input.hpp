#pragma once
// What 3D-MiniNet sees of a scan: its range image with five channels (x, y, z, intensity,
// range, normalized) and, for a model that compares scans, one range residual channel per earlier
// scan (see range_residual.hpp); a validity mask, and the per-pixel training target.
#include <vector>

#include <torch/torch.h>
#include <nlohmann/json_fwd.hpp>

#include "core/learning/intensity_encoding.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/range_image.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::learning {

/// The channels every model sees; residual channels follow them.
inline constexpr int kScanChannels = 5;
/// The scan's channels and one per residual channel (see residualChannels).
inline int inputChannels(std::size_t residuals) {
  return kScanChannels + static_cast<int>(residuals);
}

/// Per-channel mean and standard deviation of the training images (stored with the model).
struct Normalization {
  std::vector<float> mean = std::vector<float>(kScanChannels, 0.0f);
  std::vector<float> std = std::vector<float>(kScanChannels, 1.0f);
  /// No scaling, for `channels` channels.
  static Normalization identity(int channels);
  int channels() const { return static_cast<int>(mean.size()); }
  nlohmann::json toJson() const;
  /// Throws Error when the lists differ in length or a deviation is not positive.
  static Normalization fromJson(const nlohmann::json& j);
};

struct NetworkInput {
  torch::Tensor image;  ///< [5 + residuals, H, W] float, normalized, 0 where empty
  torch::Tensor mask;   ///< [1, H, W] float, 1 where a point is
  RangeImage pixels;    ///< which point each pixel shows
};

/// The raw (unnormalized) channels of a scan, intensity as `intensity` says, then one channel per
/// entry of `residuals` (each one value per point); `normalization` is applied when given.
NetworkInput makeInput(const Scan& scan, int rows, int cols, IntensityEncoding intensity,
                       const Normalization* normalization, const RangeResiduals& residuals = {});
/// Per pixel: 1 moving, 0 static, -100 ignored (no point, or unlabeled).
torch::Tensor makeTarget(const Labels& labels, const RangeImage& pixels);
/// Mean and standard deviation of the raw channels over the valid pixels of some scans.
Normalization estimateNormalization(const std::vector<NetworkInput>& raw_inputs);

inline constexpr std::int64_t kIgnore = -100;

/// Mirrors images left-right: the column order reverses, the azimuth changes sign, so y does too.
void flipHorizontally(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target,
                      const Normalization& n);

// Augmentations for what one training set does not vary enough. All work on a normalized crop
// ([channels, H, W] image, [1, H, W] mask) and leave empty pixels empty.

/// Moves the sensor `dz_m` metres down (every point's z rises by dz): mounts from a hand-held
/// 1.4 m to a car roof's 1.8 m put the ground at other heights.
void shiftHeight(torch::Tensor& image, const torch::Tensor& mask, float dz_m,
                 const Normalization& n);
/// Scales the scene about the sensor by `factor` (x, y, z and range): people from 1.55 to 1.92 m
/// tall, cars and doorways of other sizes.
void scaleScene(torch::Tensor& image, const torch::Tensor& mask, float factor,
                const Normalization& n);
/// Empties each shown pixel with probability `fraction` (its target becomes ignored): the holes
/// of rings and columns recovered from other writers' files, returns lost to dark surfaces.
void dropPixels(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target, double fraction);

/// `columns` columns of `t` (along its last dimension) from `offset` on, wrapping around the end
/// as a sweep does: the same values as t.roll(-offset).narrow(0, columns), without moving the
/// whole image.
torch::Tensor wrappedCrop(const torch::Tensor& t, std::int64_t offset, std::int64_t columns);

}  // namespace dynalabel::learning
