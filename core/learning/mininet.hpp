#pragma once
// 3D-MiniNet (Alonso et al., 2020) for two classes, static and moving, on the range image.
//
// The projection learning module works on non-overlapping 4 x 4 point groups of the range image
// (x, y, z, intensity, range, then any residual channels): per point the raw features, the
// features relative to the group mean and the distance to it (2 x channels + 1) feed a local branch
// (shared per-point MLP, max over the group), a context branch (the group means at dilations 1, 2,
// 3) and a spatial branch (a linear map of the whole 4 x 4 group); concatenated, re-weighted by
// channel attention and reduced to C channels. The MiniNet backbone runs at group resolution (a
// quarter of the rows and columns): depthwise-separable residual blocks, two downsamplings with
// dilated blocks in the deepest stage, a bilinear decoder with skips, and a higher-resolution skip
// branch. Logits, not features, are upsampled to full resolution (cheap on a CPU).
#include <string>

#include <torch/torch.h>

#include "core/learning/variant.hpp"

namespace dynalabel::learning {

struct MiniNetShape {
  int channels = 128;   ///< C
  int high_blocks = 1;  ///< blocks at group resolution
  int mid_blocks = 3;   ///< blocks at 1/2 group resolution
  int deep_blocks = 8;  ///< dilated blocks at 1/4 group resolution
  static MiniNetShape of(Variant variant);
};

inline constexpr int kClasses = 2;  ///< static, moving
inline constexpr int kGroup = 4;    ///< point groups are 4 x 4 pixels

class ProjectionModuleImpl : public torch::nn::Module {
 public:
  ProjectionModuleImpl(int channels, int input_channels);
  /// [B, input channels, H, W] image and [B, 1, H, W] validity mask -> [B, C, H/4, W/4].
  torch::Tensor forward(const torch::Tensor& image, const torch::Tensor& mask);

 private:
  int point_features_;
  torch::nn::Linear local1{nullptr}, spatial{nullptr};
  torch::nn::Conv2d local2{nullptr}, context1{nullptr}, context2{nullptr}, context3{nullptr},
      reduce{nullptr};
  torch::nn::BatchNorm2d local_bn{nullptr}, spatial_bn{nullptr}, context_bn{nullptr},
      reduce_bn{nullptr};
  torch::nn::Linear attention1{nullptr}, attention2{nullptr};
};
TORCH_MODULE(ProjectionModule);

/// Depthwise 3x3 (dilated) -> pointwise expand x2 -> pointwise back, with a residual.
class SeparableBlockImpl : public torch::nn::Module {
 public:
  SeparableBlockImpl(int channels, int dilation);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d depthwise{nullptr}, expand{nullptr}, project{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
};
TORCH_MODULE(SeparableBlock);

/// A stride-2 depthwise-separable downsampling.
class DownsampleImpl : public torch::nn::Module {
 public:
  DownsampleImpl(int in, int out);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d depthwise{nullptr}, pointwise{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(Downsample);

class MiniNet3DImpl : public torch::nn::Module {
 public:
  /// `input_channels`: the scan's five and its residual channels.
  explicit MiniNet3DImpl(Variant variant, int input_channels = 5);
  /// [B, input channels, H, W] normalized image, [B, 1, H, W] mask -> [B, 2, H, W] logits. H
  /// must be a multiple of 16 and W a multiple of 16.
  torch::Tensor forward(const torch::Tensor& image, const torch::Tensor& mask);
  std::int64_t parameterCount();
  Variant variant() const { return variant_; }
  int inputChannels() const { return input_channels_; }

 private:
  Variant variant_;
  int input_channels_;
  ProjectionModule projection{nullptr};
  torch::nn::Sequential high{nullptr}, mid{nullptr}, deep{nullptr};
  Downsample down1{nullptr}, down2{nullptr};
  torch::nn::Conv2d skip{nullptr}, fuse_mid{nullptr}, fuse_high{nullptr}, head{nullptr};
  torch::nn::BatchNorm2d skip_bn{nullptr}, fuse_mid_bn{nullptr}, fuse_high_bn{nullptr};
};
TORCH_MODULE(MiniNet3D);

}  // namespace dynalabel::learning
