#include "core/learning/validation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/learning/knn_vote.hpp"
#include "core/learning/moving_probability.hpp"
#include "core/learning/predictor_options.hpp"

namespace dynalabel::learning {
namespace {

// Adds the scan's scored points to one confusion per threshold, as inference labels them: the
// pixel's probability, or with the sample's voters the k-NN vote at that threshold, stored as a
// byte.
void count(const Sample& s, const torch::Tensor& probability, const std::vector<float>& thresholds,
           const std::vector<int>& static_up_to, std::vector<evaluation::Confusion>& out) {
  const torch::Tensor flat = probability.flatten().contiguous();
  const float* p = flat.data_ptr<float>();
  const bool vote = s.hasVoters();
  if (vote && s.scored_voters_from.size() != s.scored_pixels.size() + 1)
    throw std::invalid_argument("a validation scan has voters for " +
                                std::to_string(s.scored_voters_from.size() - 1) + " of its " +
                                std::to_string(s.scored_pixels.size()) + " scored points");
  for (std::size_t k = 0; k < s.scored_pixels.size(); ++k) {
    const bool truth = s.scored_moving[k] != 0;
    const float own = p[s.scored_pixels[k]];
    const std::int32_t* voters = vote ? s.scored_voters.data() + s.scored_voters_from[k] : nullptr;
    const int voting =
        vote ? static_cast<int>(s.scored_voters_from[k + 1] - s.scored_voters_from[k]) : 0;
    for (std::size_t t = 0; t < thresholds.size(); ++t) {
      const float moving =
          vote ? knnVote(p, voters, voting, own, thresholds[t], static_up_to[t]) : own;
      out[t].add(storedProbability(moving) > static_up_to[t], truth);
    }
  }
}

}  // namespace

ValidationScore scoreOf(const evaluation::Confusion& c) {
  return {c.iou(), c.precision(), c.recall()};
}

ThresholdConfusions validate(MiniNet3D& net, const std::vector<Sample>& samples,
                             const std::array<float, 2>& class_weights,
                             const std::vector<float>& thresholds,
                             const Normalization* mirror_average) {
  torch::NoGradGuard no_grad;
  net->eval();
  std::vector<int> static_up_to;
  for (const float t : thresholds) static_up_to.push_back(staticUpTo(t));
  ThresholdConfusions out;
  out.plain.resize(thresholds.size());
  if (mirror_average != nullptr) out.mirror_averaged.resize(thresholds.size());
  for (const auto& s : samples)
    if (s.set >= out.plain_by_set.size())
      out.plain_by_set.resize(s.set + 1, std::vector<evaluation::Confusion>(thresholds.size()));
  for (const auto& s : samples) {
    const torch::Tensor image = s.floatImage(), mask = s.floatMask();
    const torch::Tensor plain = movingProbability(net, image, mask, class_weights, nullptr);
    count(s, plain, thresholds, static_up_to, out.plain_by_set[s.set]);
    if (mirror_average != nullptr)
      count(s,
            mirrorAveraged(plain,
                           mirrorProbability(net, image, mask, class_weights, *mirror_average)),
            thresholds, static_up_to, out.mirror_averaged);
  }
  net->train();
  // The pooled counts are the sets' added up.
  for (const auto& of_set : out.plain_by_set)
    for (std::size_t t = 0; t < thresholds.size(); ++t) out.plain[t] += of_set[t];
  return out;
}

std::vector<ValidationScore> scoresBySet(const ThresholdConfusions& confusions, std::size_t t,
                                         std::size_t sets) {
  std::vector<ValidationScore> out(sets);
  for (std::size_t k = 0; k < sets && k < confusions.plain_by_set.size(); ++k) {
    const evaluation::Confusion& c = confusions.plain_by_set[k].at(t);
    if (c.tp + c.fp + c.fn + c.tn > 0) out[k] = scoreOf(c);
  }
  return out;
}

std::vector<float> thresholdGrid() {
  std::vector<float> grid;
  for (int k = 1; k <= 19; ++k) grid.push_back(0.05f * static_cast<float>(k));
  return grid;
}

std::pair<float, ValidationScore> bestThreshold(
    const std::vector<float>& thresholds, const std::vector<evaluation::Confusion>& confusions,
    float usual) {
  if (thresholds.empty() || thresholds.size() != confusions.size())
    throw std::invalid_argument("bestThreshold: one confusion per threshold, at least one");
  std::size_t best = 0;
  for (std::size_t k = 1; k < thresholds.size(); ++k) {
    const double gain = confusions[k].iou() - confusions[best].iou();
    if (gain > 1e-9 ||
        (gain > -1e-9 && std::abs(thresholds[k] - usual) < std::abs(thresholds[best] - usual)))
      best = k;
  }
  return {thresholds[best], scoreOf(confusions[best])};
}

}  // namespace dynalabel::learning
