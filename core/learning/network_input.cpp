#include "core/learning/network_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace dynalabel::learning {

Normalization Normalization::identity(int channels) {
  Normalization n;
  n.mean.assign(static_cast<std::size_t>(channels), 0.0f);
  n.std.assign(static_cast<std::size_t>(channels), 1.0f);
  return n;
}

nlohmann::json Normalization::toJson() const {
  return {{"mean", mean}, {"std", std}};
}

Normalization Normalization::fromJson(const nlohmann::json& j) {
  Normalization n;
  n.mean = j.at("mean").get<std::vector<float>>();
  n.std = j.at("std").get<std::vector<float>>();
  if (n.mean.size() != n.std.size() || n.mean.size() < kScanChannels)
    fail("the normalization needs a mean and a deviation for each of at least " +
         std::to_string(kScanChannels) + " channels");
  for (const float s : n.std)
    if (!(s > 0.0f)) fail("the normalization's deviations must be positive");
  return n;
}

std::string toString(IntensityEncoding encoding) {
  switch (encoding) {
    case IntensityEncoding::ScanRank:
      return "scan_rank";
    case IntensityEncoding::None:
      return "none";
    case IntensityEncoding::Raw:
      break;
  }
  return "raw";
}

IntensityEncoding parseIntensityEncoding(const std::string& name) {
  if (name == "scan_rank" || name == "scan-rank") return IntensityEncoding::ScanRank;
  if (name == "raw") return IntensityEncoding::Raw;
  if (name == "none") return IntensityEncoding::None;
  fail("unknown intensity encoding '" + name + "' (scan-rank, raw or none)");
}

namespace {

/// A float's bits as an unsigned key in the same order (negatives flipped below positives).
std::uint32_t orderedKey(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

/// Each shown point's intensity as its mid-rank among the shown points, in [0, 1]. A radix sort
/// of the keys (four byte passes) instead of a comparison sort: 131k returns per scan, at every
/// inference.
std::vector<float> intensityRanks(const Scan& scan, const RangeImage& pixels) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order, buffer;  // key, point
  for (int r = 0; r < pixels.rows(); ++r)
    for (int c = 0; c < pixels.cols(); ++c)
      if (!pixels.empty(r, c)) {
        const auto k = static_cast<std::uint32_t>(pixels.index(r, c));
        order.push_back({orderedKey(scan.intensity[k]), k});
      }
  buffer.resize(order.size());
  for (int shift = 0; shift < 32; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (const auto& e : order) ++start[((e.first >> shift) & 0xffu) + 1];
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    for (const auto& e : order) buffer[start[(e.first >> shift) & 0xffu]++] = e;
    order.swap(buffer);
  }
  std::vector<float> rank(scan.size(), 0.0f);
  if (order.size() < 2) return rank;
  const float last = static_cast<float>(order.size() - 1);
  for (std::size_t lo = 0; lo < order.size();) {
    std::size_t hi = lo;
    while (hi + 1 < order.size() && order[hi + 1].first == order[lo].first) ++hi;
    const float mid = 0.5f * static_cast<float>(lo + hi) / last;  // ties share their mean rank
    for (std::size_t j = lo; j <= hi; ++j) rank[order[j].second] = mid;
    lo = hi + 1;
  }
  return rank;
}

}  // namespace

NetworkInput makeInput(const Scan& scan, int rows, int cols, IntensityEncoding intensity,
                       const Normalization* normalization, const RangeResiduals& residuals) {
  const int channels = inputChannels(residuals.size());
  for (const auto& r : residuals)
    if (r.size() != scan.size()) fail("a residual channel needs one value per point of the scan");
  if (normalization && normalization->channels() != channels)
    fail("the normalization has " + std::to_string(normalization->channels()) +
         " channels, the input " + std::to_string(channels));
  NetworkInput in;
  in.pixels = RangeImage::fromScan(scan, rows, cols);
  const std::vector<float> ranks = intensity == IntensityEncoding::ScanRank
                                       ? intensityRanks(scan, in.pixels)
                                       : std::vector<float>();
  in.image = torch::zeros({channels, rows, cols});
  in.mask = torch::zeros({1, rows, cols});
  auto image = in.image.accessor<float, 3>();
  auto mask = in.mask.accessor<float, 3>();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::int32_t i = in.pixels.index(r, c);
      if (i == RangeImage::kEmpty) continue;
      const auto k = static_cast<std::size_t>(i);
      float shown_intensity = 0.0f;  // IntensityEncoding::None
      if (intensity == IntensityEncoding::ScanRank)
        shown_intensity = ranks[k];
      else if (intensity == IntensityEncoding::Raw)
        shown_intensity = scan.intensity[k];
      const float values[kScanChannels] = {scan.xyz[k].x(), scan.xyz[k].y(), scan.xyz[k].z(),
                                           shown_intensity, in.pixels.range(r, c)};
      for (int ch = 0; ch < channels; ++ch) {
        const float v = ch < kScanChannels ? values[ch] : residuals[ch - kScanChannels][k];
        image[ch][r][c] =
            normalization ? (v - normalization->mean[ch]) / normalization->std[ch] : v;
      }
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
  const int channels = raw.empty() ? kScanChannels : static_cast<int>(raw.front().image.size(0));
  Normalization n = Normalization::identity(channels);
  std::vector<double> sum(static_cast<std::size_t>(channels), 0.0), sq = sum;
  double count = 0;
  for (const auto& in : raw) {
    if (in.image.size(0) != channels) fail("the images to normalize differ in their channels");
    const torch::Tensor valid = in.mask[0] > 0.5f;
    count += valid.sum().item<double>();
    for (int ch = 0; ch < channels; ++ch) {
      const torch::Tensor v = in.image[ch].masked_select(valid).to(torch::kDouble);
      sum[ch] += v.sum().item<double>();
      sq[ch] += (v * v).sum().item<double>();
    }
  }
  for (int ch = 0; ch < channels; ++ch) {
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

void shiftHeight(torch::Tensor& image, const torch::Tensor& mask, float dz_m,
                 const Normalization& n) {
  image.select(-3, 2).add_(mask.select(-3, 0) * (dz_m / n.std[2]));
}

void scaleScene(torch::Tensor& image, const torch::Tensor& mask, float factor,
                const Normalization& n) {
  // raw v' = f v, so normalized v_n' = f v_n + (f - 1) m / s, where a point is.
  const torch::Tensor valid = mask.select(-3, 0);
  for (const int ch : {0, 1, 2, 4}) {
    torch::Tensor v = image.select(-3, ch);
    v.mul_(factor).add_(valid * ((factor - 1.0f) * n.mean[ch] / n.std[ch]));
  }
}

void dropPixels(torch::Tensor& image, torch::Tensor& mask, torch::Tensor& target, double fraction) {
  if (fraction <= 0.0) return;
  const torch::Tensor keep = (torch::rand(mask.sizes()) >= fraction).to(mask.dtype());  // [1, H, W]
  mask.mul_(keep);
  image.mul_(keep);
  target.masked_fill_(keep.select(-3, 0) < 0.5f, kIgnore);
}

torch::Tensor wrappedCrop(const torch::Tensor& t, std::int64_t offset, std::int64_t columns) {
  const std::int64_t width = t.size(-1);
  offset = ((offset % width) + width) % width;
  if (offset + columns <= width) return t.narrow(-1, offset, columns);
  const std::int64_t head = width - offset;
  return torch::cat({t.narrow(-1, offset, head), t.narrow(-1, 0, columns - head)}, -1);
}

}  // namespace dynalabel::learning
