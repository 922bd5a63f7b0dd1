#include "core/learning/temporal_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/learning/predictor_options.hpp"

namespace dynalabel::learning {
namespace {

float logOdds(float p) {
  return std::log(p / (1.0f - p));
}

/// Calls body(i) for every i in [0, n), in chunks on all cores.
template <typename Body>
void inChunks(std::size_t n, Body&& body) {
  constexpr std::size_t kChunk = 8192;
  parallelFor((n + kChunk - 1) / kChunk, 0, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) body(i);
  });
}

/// A probability's log-odds as evidence for moving, counted from the model's operating point, not
/// from 0.5: a model that decides at 0.3 calls 0.4 moving, and summing it as static evidence would
/// erase what it finds.
class Evidence {
 public:
  Evidence(float threshold, float clamp_probability)
      : eps_(1.0f - clamp_probability),  // the network's own 0 and 1 are as sure as the clamp
        limit_(logOdds(clamp_probability)),
        even_(logOdds(std::clamp(threshold, eps_, 1.0f - eps_))),
        static_up_to_(staticUpTo(threshold)) {}

  /// Of the network's own probability.
  float of(std::uint8_t probability) const {
    return logOdds(std::clamp(probability / 255.0f, eps_, 1.0f - eps_)) - even_;
  }
  /// Of a probability `decide` stored: it may lie beyond the network's clamp (the clamp is
  /// counted from the threshold); 0 and 255 stand for half a step inside.
  float ofFused(std::uint8_t probability) const {
    constexpr float kHalfStep = 0.5f / 255.0f;
    return logOdds(std::clamp(probability / 255.0f, kHalfStep, 1.0f - kHalfStep)) - even_;
  }
  float clamped(float l) const { return std::clamp(l, -limit_, limit_); }
  void decide(float l, std::uint8_t& probability, Label& label) const {
    probability = storedProbability(1.0f / (1.0f + std::exp(-(l + even_))));
    label = label::make(probability > static_up_to_ ? label::kMoving : label::kStatic);
  }

 private:
  float eps_, limit_, even_;
  int static_up_to_;
};

}  // namespace

TemporalFusion::TemporalFusion(SensorModel sensor, TemporalFusionOptions options)
    : sensor_(std::move(sensor)), options_(options) {}

std::int64_t TemporalFusion::previousNear(const Eigen::Vector3f& here, int pixel) const {
  const int ring = pixel / sensor_.columns, column = pixel % sensor_.columns;
  float best = options_.radius_m * options_.radius_m;
  std::int64_t nearest = -1;
  for (int r = std::max(ring - 1, 0); r <= std::min(ring + 1, sensor_.rings - 1); ++r)
    for (int dc = -1; dc <= 1; ++dc) {
      const int c = (column + dc + sensor_.columns) % sensor_.columns;  // the sweep wraps
      const std::int32_t k = zbuffer_[static_cast<std::size_t>(r * sensor_.columns + c)];
      if (k < 0) continue;
      const float d = (previous_here_[static_cast<std::size_t>(k)] - here).squaredNorm();
      if (d <= best) best = d, nearest = k;
    }
  return nearest;
}

void TemporalFusion::fuse(const Scan& scan, std::vector<std::uint8_t>& probability, Labels& labels,
                          float threshold) {
  if (probability.size() != scan.size() || labels.size() != scan.size())
    fail("temporal fusion: " + std::to_string(probability.size()) + " probabilities and " +
         std::to_string(labels.size()) + " labels for " + std::to_string(scan.size()) + " points");
  // The previous scan seen from here: per pixel the point nearest to the sensor.
  const Eigen::Isometry3f to_here = scan.pose.inverse().cast<float>();
  previous_here_.resize(previous_world_.size());
  std::vector<int> previous_pixel(previous_world_.size(), -1);
  inChunks(previous_world_.size(), [&](std::size_t k) {
    if (std::isnan(previous_log_odds_[k])) return;  // no return there
    previous_here_[k] = to_here * previous_world_[k];
    previous_pixel[k] = sensor_.pixelOf(previous_here_[k]);
  });
  zbuffer_.assign(static_cast<std::size_t>(sensor_.rings) * sensor_.columns, -1);
  std::vector<float> zrange(zbuffer_.size(), std::numeric_limits<float>::infinity());
  for (std::size_t k = 0; k < previous_world_.size(); ++k) {
    if (previous_pixel[k] < 0) continue;
    const auto pixel = static_cast<std::size_t>(previous_pixel[k]);
    const float range = previous_here_[k].norm();
    if (range < zrange[pixel])
      zrange[pixel] = range, zbuffer_[pixel] = static_cast<std::int32_t>(k);
  }

  const Evidence evidence(threshold, options_.clamp_probability);
  const Eigen::Isometry3f to_world = scan.pose.cast<float>();
  std::vector<Eigen::Vector3f> world(scan.size());
  std::vector<float> log_odds(scan.size(), std::numeric_limits<float>::quiet_NaN());
  inChunks(scan.size(), [&](std::size_t i) {
    const int pixel = sensor_.pixelOf(scan.xyz[i]);
    if (pixel < 0 || labels[i] == label::make(label::kUnlabeled)) return;
    float l = evidence.of(probability[i]);
    const std::int64_t before = previousNear(scan.xyz[i], pixel);
    if (before >= 0) l = evidence.clamped(l + previous_log_odds_[static_cast<std::size_t>(before)]);
    evidence.decide(l, probability[i], labels[i]);
    world[i] = to_world * scan.xyz[i];
    log_odds[i] = l;
  });
  previous_world_ = std::move(world);
  previous_log_odds_ = std::move(log_odds);
}

void TemporalFusion::combineDirections(std::vector<std::uint8_t>& forward,
                                       const std::vector<std::uint8_t>& own, Labels& labels,
                                       float threshold) const {
  const std::size_t n = previous_log_odds_.size();
  if (forward.size() != n || own.size() != n || labels.size() != n)
    fail("temporal fusion: " + std::to_string(forward.size()) + " and " +
         std::to_string(own.size()) + " probabilities and " + std::to_string(labels.size()) +
         " labels for the " + std::to_string(n) + " points of the scan fused last");
  const Evidence evidence(threshold, options_.clamp_probability);
  inChunks(n, [&](std::size_t i) {
    const float backward = previous_log_odds_[i];
    if (std::isnan(backward)) return;  // left out of the fusion
    evidence.decide(evidence.clamped(evidence.ofFused(forward[i]) + backward - evidence.of(own[i])),
                    forward[i], labels[i]);
  });
}

}  // namespace dynalabel::learning
