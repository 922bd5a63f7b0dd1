#include "core/learning/mininet.hpp"

#include "core/common/error.hpp"

namespace dynalabel::learning {
namespace F = torch::nn::functional;
using torch::nn::BatchNorm2d;
using torch::nn::Conv2d;
using torch::nn::Conv2dOptions;
using torch::nn::Linear;

Variant parseVariant(const std::string& name) {
  if (name == "full") return Variant::Full;
  if (name == "small") return Variant::Small;
  if (name == "tiny") return Variant::Tiny;
  fail("unknown 3D-MiniNet variant '" + name + "' (expected full, small or tiny)");
}

std::string toString(Variant v) {
  return v == Variant::Full ? "full" : v == Variant::Small ? "small" : "tiny";
}

MiniNetShape MiniNetShape::of(Variant v) {
  // Block counts chosen so the parameter counts come close to the reference's
  // (3.97 M / 1.13 M / 0.45 M).
  switch (v) {
    case Variant::Full:
      return {192, 2, 6, 15};
    case Variant::Small:
      return {128, 1, 4, 8};
    case Variant::Tiny:
      return {96, 1, 3, 4};
  }
  return {};
}

ProjectionModuleImpl::ProjectionModuleImpl(int c, int input_channels)
    : point_features_(2 * input_channels + 1) {  // raw, relative to the group mean, distance
  local1 = register_module("local1", Linear(point_features_, 32));
  local2 = register_module("local2", Conv2d(Conv2dOptions(32, 64, 1).bias(false)));
  local_bn = register_module("local_bn", BatchNorm2d(64));
  spatial = register_module("spatial", Linear(point_features_ * kGroup * kGroup, 64));
  spatial_bn = register_module("spatial_bn", BatchNorm2d(64));
  context1 = register_module("context1",
                             Conv2d(Conv2dOptions(input_channels, 16, 3).padding(1).dilation(1)));
  context2 = register_module("context2",
                             Conv2d(Conv2dOptions(input_channels, 16, 3).padding(2).dilation(2)));
  context3 = register_module("context3",
                             Conv2d(Conv2dOptions(input_channels, 16, 3).padding(3).dilation(3)));
  context_bn = register_module("context_bn", BatchNorm2d(48));
  const int joined = 64 + 64 + 48;
  attention1 = register_module("attention1", Linear(joined, joined / 8));
  attention2 = register_module("attention2", Linear(joined / 8, joined));
  reduce = register_module("reduce", Conv2d(Conv2dOptions(joined, c, 1).bias(false)));
  reduce_bn = register_module("reduce_bn", BatchNorm2d(c));
}

torch::Tensor ProjectionModuleImpl::forward(const torch::Tensor& image, const torch::Tensor& mask) {
  // Everything per point runs on the point groups as batched matrix products (one rearrangement
  // of the image); full-resolution convolutions and normalizations are far slower on a CPU.
  const auto B = image.size(0), H = image.size(2), W = image.size(3);
  const std::int64_t h = H / kGroup, w = W / kGroup, G = h * w, P = kGroup * kGroup;
  auto groups = [&](const torch::Tensor& t) {  // [B, C, H, W] -> [B, G, P, C]
    return t.reshape({B, t.size(1), h, kGroup, w, kGroup})
        .permute({0, 2, 4, 3, 5, 1})
        .reshape({B, G, P, t.size(1)});
  };
  auto to_map = [&](const torch::Tensor& t) {  // [B, G, K] -> [B, K, h, w]
    return t.permute({0, 2, 1}).reshape({B, t.size(2), h, w});
  };
  const torch::Tensor x = groups(image), m = groups(mask);
  const torch::Tensor mean =
      (x * m).sum(2, true) / m.sum(2, true).clamp_min(1.0);  // [B, G, 1, channels]
  const torch::Tensor relative = (x - mean) * m;
  const torch::Tensor point = torch::cat({x, relative, relative.slice(3, 0, 3).norm(2, 3, true)},
                                         3);  // [B, G, P, features]
  // Local: a shared per-point layer, max over the group's valid points, a group-level layer.
  const torch::Tensor l =
      torch::relu(local1(point)).masked_fill(m == 0, 0.0).amax(2);  // [B, G, 32]
  const torch::Tensor local = torch::relu(local_bn(local2(to_map(l))));
  // Spatial: the whole 4x4 group through one linear map.
  const torch::Tensor spatial_features =
      torch::relu(spatial_bn(to_map(spatial(point.reshape({B, G, P * point_features_})))));
  // Context: the neighbourhood of the group means at three dilations.
  const torch::Tensor means = to_map(mean.squeeze(2));
  const torch::Tensor context =
      torch::relu(context_bn(torch::cat({context1(means), context2(means), context3(means)}, 1)));
  const torch::Tensor joined = torch::cat({local, spatial_features, context}, 1);
  // Channel attention re-weights the three branches' features.
  const torch::Tensor weights =
      torch::sigmoid(attention2(torch::relu(attention1(joined.mean({2, 3})))))
          .unsqueeze(2)
          .unsqueeze(3);
  return torch::relu(reduce_bn(reduce(joined * weights)));
}

SeparableBlockImpl::SeparableBlockImpl(int c, int dilation) {
  depthwise = register_module("depthwise", Conv2d(Conv2dOptions(c, c, 3)
                                                      .padding({1, dilation})
                                                      .dilation({1, dilation})
                                                      .groups(c)
                                                      .bias(false)));
  bn1 = register_module("bn1", BatchNorm2d(c));
  expand = register_module("expand", Conv2d(Conv2dOptions(c, 2 * c, 1).bias(false)));
  bn2 = register_module("bn2", BatchNorm2d(2 * c));
  project = register_module("project", Conv2d(Conv2dOptions(2 * c, c, 1).bias(false)));
  bn3 = register_module("bn3", BatchNorm2d(c));
}

torch::Tensor SeparableBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(bn1(depthwise(x)));
  y = torch::relu(bn2(expand(y)));
  y = bn3(project(y));
  return torch::relu(x + y);
}

DownsampleImpl::DownsampleImpl(int in, int out) {
  depthwise = register_module(
      "depthwise", Conv2d(Conv2dOptions(in, in, 3).stride(2).padding(1).groups(in).bias(false)));
  pointwise = register_module("pointwise", Conv2d(Conv2dOptions(in, out, 1).bias(false)));
  bn = register_module("bn", BatchNorm2d(out));
}

torch::Tensor DownsampleImpl::forward(const torch::Tensor& x) {
  return torch::relu(bn(pointwise(depthwise(x))));
}

MiniNet3DImpl::MiniNet3DImpl(Variant variant, int input_channels)
    : variant_(variant), input_channels_(input_channels) {
  if (input_channels < 1) fail("3D-MiniNet needs at least one input channel");
  const MiniNetShape s = MiniNetShape::of(variant);
  const int c = s.channels;
  projection = register_module("projection", ProjectionModule(c, input_channels));
  high = register_module("high", torch::nn::Sequential());
  for (int k = 0; k < s.high_blocks; ++k) high->push_back(SeparableBlock(c, 1));
  down1 = register_module("down1", Downsample(c, c));
  mid = register_module("mid", torch::nn::Sequential());
  for (int k = 0; k < s.mid_blocks; ++k) mid->push_back(SeparableBlock(c, 1));
  down2 = register_module("down2", Downsample(c, c));
  deep = register_module("deep", torch::nn::Sequential());
  const int dilations[4] = {1, 2, 4, 8};
  for (int k = 0; k < s.deep_blocks; ++k) deep->push_back(SeparableBlock(c, dilations[k % 4]));
  skip = register_module("skip", Conv2d(Conv2dOptions(c, c / 2, 1).bias(false)));
  skip_bn = register_module("skip_bn", BatchNorm2d(c / 2));
  fuse_mid = register_module("fuse_mid", Conv2d(Conv2dOptions(c, c, 1).bias(false)));
  fuse_mid_bn = register_module("fuse_mid_bn", BatchNorm2d(c));
  fuse_high = register_module("fuse_high",
                              Conv2d(Conv2dOptions(c + c / 2, c / 2, 3).padding(1).bias(false)));
  fuse_high_bn = register_module("fuse_high_bn", BatchNorm2d(c / 2));
  head = register_module("head", Conv2d(Conv2dOptions(c / 2, kClasses, 1)));
}

torch::Tensor MiniNet3DImpl::forward(const torch::Tensor& image, const torch::Tensor& mask) {
  const auto H = image.size(2), W = image.size(3);
  if (image.size(1) != input_channels_)
    fail("this 3D-MiniNet takes " + std::to_string(input_channels_) + " input channels, got " +
         std::to_string(image.size(1)));
  if (H % 16 != 0 || W % 16 != 0)
    fail("3D-MiniNet needs image sizes divisible by 16, got " + std::to_string(H) + " x " +
         std::to_string(W));
  const torch::Tensor p = projection(image, mask);  // H/4 x W/4
  const torch::Tensor h = high->forward(p);
  const torch::Tensor m = mid->forward(down1(h));  // H/8 x W/8
  torch::Tensor d = deep->forward(down2(m));       // H/16 x W/16
  auto up = [](const torch::Tensor& t, const torch::Tensor& like) {
    return F::interpolate(t, F::InterpolateFuncOptions()
                                 .size(std::vector<std::int64_t>{like.size(2), like.size(3)})
                                 .mode(torch::kBilinear)
                                 .align_corners(false));
  };
  torch::Tensor x = torch::relu(fuse_mid_bn(fuse_mid(up(d, m) + m)));
  const torch::Tensor high_skip = torch::relu(skip_bn(skip(p)));  // the higher-resolution branch
  x = torch::relu(fuse_high_bn(fuse_high(torch::cat({up(x, h) + h, high_skip}, 1))));
  const torch::Tensor logits = head(x);  // 2 channels at H/4 x W/4
  return F::interpolate(logits, F::InterpolateFuncOptions()
                                    .size(std::vector<std::int64_t>{H, W})
                                    .mode(torch::kBilinear)
                                    .align_corners(false));
}

std::int64_t MiniNet3DImpl::parameterCount() {
  std::int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace dynalabel::learning
