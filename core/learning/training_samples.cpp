#include "core/learning/training_samples.hpp"

#include <array>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/learning/knn_vote.hpp"

namespace dynalabel::learning {
namespace {

/// The points of `scan` that eval would score: those with a pixel (the network labels no other
/// point) whose ground truth counts inside the range window; with `knn`, also their voters.
void keepScoredPoints(const LabelledScan& s, const RangeImage& pixels,
                      const evaluation::EvalOptions& eval, const PredictorOptions* knn,
                      Sample& out) {
  const int rows = pixels.rows(), cols = pixels.cols();
  for (std::size_t i = 0; i < s.scan.size(); ++i) {
    if (!s.scan.hasReturn(i) || s.scan.ring[i] >= rows || s.scan.column[i] >= cols) continue;
    const auto truth = evaluation::pointTruth(s.scan, i, s.labels, eval);
    if (truth != evaluation::PointTruth::Static && truth != evaluation::PointTruth::Moving)
      continue;
    out.scored_pixels.push_back(s.scan.ring[i] * cols + s.scan.column[i]);
    out.scored_moving.push_back(truth == evaluation::PointTruth::Moving ? 1 : 0);
    if (knn == nullptr) continue;
    std::array<std::int32_t, kMaxKnnVoters> voters;
    const int count =
        knnVoters(pixels, s.scan.ring[i], s.scan.column[i], s.scan.range(i), *knn, voters.data());
    out.addVoters(voters.data(), count);
  }
}

}  // namespace

void Sample::addVoters(const std::int32_t* voters, int count) {
  if (scored_voters_from.empty()) scored_voters_from.push_back(0);
  scored_voters.insert(scored_voters.end(), voters, voters + count);
  scored_voters_from.push_back(static_cast<std::uint32_t>(scored_voters.size()));
}

std::vector<Sample> loadSamples(const ScanSource& source, const TrainConfig& config,
                                bool validation, const evaluation::EvalOptions& eval,
                                const jobs::JobContext& context, const std::string& stage) {
  const PredictorOptions knn;  // infer's vote
  std::vector<Sample> out;
  const ResidualForm form = config.residual_form.value_or(kFreshTrainingResidualForm);
  if (!source.set_of.empty() && source.set_of.size() != source.size)
    throw std::invalid_argument("a scan source names the sets of " +
                                std::to_string(source.set_of.size()) + " of its " +
                                std::to_string(source.size) + " scans");
  for (const std::size_t set : source.set_of)
    if (set >= source.set_names.size())
      throw std::invalid_argument("a scan source's scan is of set " + std::to_string(set) + " of " +
                                  std::to_string(source.set_names.size()));
  for (std::size_t k = 0; k < source.size; ++k) {
    context.throwIfCancelled();
    const auto s = source.read(k);
    if (!s || s->labels.size() != s->scan.size()) continue;
    if (s->residuals.size() != residualChannels(config.residual_offsets.size(), form))
      fail("a scan to learn from comes with " + std::to_string(s->residuals.size()) +
           " residual channels; the training compares each scan with " +
           std::to_string(config.residual_offsets.size()) + " earlier ones (residual form " +
           toString(form) + ")");
    NetworkInput in =
        makeInput(s->scan, source.rows, source.columns, *config.intensity, nullptr, s->residuals);
    torch::Tensor target = makeTarget(s->labels, in.pixels);
    target.masked_fill_(target == kIgnore, -1);
    Sample& sample = out.emplace_back();
    sample.image = in.image;
    sample.mask = in.mask;
    sample.target = target.to(torch::kChar);
    if (!source.set_of.empty()) sample.set = source.set_of[k];
    if (validation)
      keepScoredPoints(*s, in.pixels, eval, config.validation_knn ? &knn : nullptr, sample);
    context.report(stage, k + 1, source.size);
  }
  return out;
}

void normalize(std::vector<Sample>& samples, const Normalization& n) {
  for (auto& s : samples) {
    for (int ch = 0; ch < n.channels(); ++ch)
      s.image[ch].sub_(n.mean[ch]).div_(n.std[ch]).mul_(s.mask[0]);
    s.image = s.image.to(torch::kHalf);
    s.mask = s.mask.to(torch::kHalf);
  }
}

}  // namespace dynalabel::learning
