#pragma once
// A convolution and a batch normalization whose parameters and buffers all hold one value: for
// tests of the weights a training keeps beside its network's.
#include <torch/torch.h>

namespace dynalabel::test {

inline torch::nn::Sequential filledNetwork(float value) {
  torch::nn::Sequential net(torch::nn::Conv2d(torch::nn::Conv2dOptions(1, 2, 1)),
                            torch::nn::BatchNorm2d(2));
  torch::NoGradGuard no_gradients;
  for (auto& p : net->parameters()) p.fill_(value);
  for (auto& b : net->buffers()) b.fill_(value);
  return net;
}

}  // namespace dynalabel::test
