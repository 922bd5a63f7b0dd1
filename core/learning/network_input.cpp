#include "core/learning/network_input.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace dynalabel::learning {

nlohmann::json Normalization::toJson() const {
  return {{"mean", mean}, {"std", std}};
}

Normalization Normalization::fromJson(const nlohmann::json& j) {
  Normalization n;
  n.mean = j.at("mean").get<std::array<float, 5>>();
  n.std = j.at("std").get<std::array<float, 5>>();
  return n;
}

NetworkInput makeInput(const Scan& scan, int rows, int cols, const Normalization* normalization) {
  NetworkInput in;
  in.pixels = RangeImage::fromScan(scan, rows, cols);
  in.image = torch::zeros({5, rows, cols});
  in.mask = torch::zeros({1, rows, cols});
  auto image = in.image.accessor<float, 3>();
  auto mask = in.mask.accessor<float, 3>();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::int32_t i = in.pixels.index(r, c);
      if (i == RangeImage::kEmpty) continue;
      const auto k = static_cast<std::size_t>(i);
      const float values[5] = {scan.xyz[k].x(), scan.xyz[k].y(), scan.xyz[k].z(), scan.intensity[k],
                               in.pixels.range(r, c)};
      for (int ch = 0; ch < 5; ++ch)
        image[ch][r][c] = normalization
                              ? (values[ch] - normalization->mean[ch]) / normalization->std[ch]
                              : values[ch];
      mask[0][r][c] = 1.0f;
    }
  return in;
}

torch::Tensor makeTarget(const Labels& labels, const RangeImage& pixels) {
  torch::Tensor target = torch::full({pixels.rows(), pixels.cols()}, kIgnore, torch::kLong);
  auto t = target.accessor<std::int64_t, 2>();
  for (int r = 0; r < pixels.rows(); ++r)
    for (int c = 0; c < pixels.cols(); ++c) {
      const std::int32_t i = pixels.index(r, c);
      if (i == RangeImage::kEmpty || static_cast<std::size_t>(i) >= labels.size()) continue;
      const Label l = labels[static_cast<std::size_t>(i)];
      if (label::classOf(l) == label::kUnlabeled) continue;
      t[r][c] = label::isMoving(l) ? 1 : 0;
    }
  return target;
}

Normalization estimateNormalization(const std::vector<NetworkInput>& raw) {
  Normalization n;
  double sum[5] = {0, 0, 0, 0, 0}, sq[5] = {0, 0, 0, 0, 0}, count = 0;
  for (const auto& in : raw) {
    const torch::Tensor valid = in.mask[0] > 0.5f;
    count += valid.sum().item<double>();
    for (int ch = 0; ch < 5; ++ch) {
      const torch::Tensor v = in.image[ch].masked_select(valid).to(torch::kDouble);
      sum[ch] += v.sum().item<double>();
      sq[ch] += (v * v).sum().item<double>();
    }
  }
  for (int ch = 0; ch < 5; ++ch) {
    if (count < 1) break;
    const double mean = sum[ch] / count;
    n.mean[ch] = static_cast<float>(mean);
    n.std[ch] =
        static_cast<float>(std::max(1e-3, std::sqrt(std::max(0.0, sq[ch] / count - mean * mean))));
  }
  return n;
}

void flipHorizontally(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target,
                      const Normalization& n) {
  image = image.flip({-1});
  mask = mask.flip({-1});
  target = target.flip({-1});
  // y -> -y in raw units: normalized y' = (-(y_n * s + m) - m) / s = -y_n - 2 m / s, where valid.
  torch::Tensor y = image.select(-3, 1);
  y.mul_(-1.0f).sub_(2.0f * n.mean[1] / n.std[1]);
  y.mul_(mask.select(-3, 0));
}

torch::Tensor wrappedCrop(const torch::Tensor& t, std::int64_t offset, std::int64_t columns) {
  const std::int64_t width = t.size(-1);
  offset = ((offset % width) + width) % width;
  if (offset + columns <= width) return t.narrow(-1, offset, columns);
  const std::int64_t head = width - offset;
  return torch::cat({t.narrow(-1, offset, head), t.narrow(-1, 0, columns - head)}, -1);
}

}  // namespace dynalabel::learning
