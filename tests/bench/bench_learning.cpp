// 3D-MiniNet on this CPU, per variant: inference per 64 x 2048 scan (target for `small`:
// <= 100 ms, faster than the 10 Hz sensor), and training throughput in crops per second: a
// training step's forward half (graph and loss, no backward) against the whole step (backward and
// Adam too), for crop widths 256/512/1024 at the paper's batch of 3, so where the training time
// goes shows in one run. The baseline in the same run builds the network input alone (range image
// projection and normalization), the batch assembly from scans kept in memory (what a loader
// thread could overlap), and a step on one core against every core, with oneDNN on and off.
// A model that compares scans: the residuals against 1, 3 or 8 earlier scans (deskewing included)
// and its wider network input, against the scan alone. The temporal fusion after the network
// against the network with its k-NN vote. The height jitter that re-projects a crop
// against the one that moves its z. Weights are untrained: a pass takes as long either way.
#include <array>
#include <filesystem>

#include <benchmark/benchmark.h>

#include <ATen/Context.h>

#include "core/common/parallel.hpp"
#include "core/learning/lovasz_loss.hpp"
#include "core/learning/mininet.hpp"
#include "core/learning/network_input.hpp"
#include "core/learning/predictor.hpp"
#include "core/learning/sensor_height_view.hpp"
#include "core/learning/temporal_fusion.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/range_residual.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

const Scan& crowdScan() {
  static const Scan scan = [] {
    const auto world = sim::buildTown({sim::Scenario::Crowd, 1, 10.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
    return lidar.simulate(5, 0.6).scan;
  }();
  return scan;
}

/// Nine scans of a crowd, in memory, with the sensor's poses.
const InMemorySequence& crowdSequence() {
  static const InMemorySequence sequence = [] {
    const auto world = sim::buildTown({sim::Scenario::Crowd, 1, 10.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
    std::vector<Scan> scans;
    for (std::size_t k = 0; k < 9; ++k)
      scans.push_back(lidar.simulate(k, 0.1 * static_cast<double>(k + 1)).scan);
    return InMemorySequence(SensorModel::os1_64(), std::move(scans));
  }();
  return sequence;
}

std::vector<int> firstOffsets(std::int64_t count) {
  std::vector<int> offsets;
  for (int k = 1; k <= count; ++k) offsets.push_back(k);
  return offsets;
}

std::string modelFile(learning::Variant variant, const std::vector<int>& residual_offsets = {}) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dynalabel-bench-" + learning::toString(variant) + "-" +
                     std::to_string(residual_offsets.size()) + ".pt");
  learning::ModelInfo info;
  info.variant = variant;
  info.intensity = learning::IntensityEncoding::ScanRank;  // as train writes models now
  info.residual_offsets = residual_offsets;
  info.normalization = learning::Normalization::identity(info.inputChannels());
  learning::MiniNet3D net(variant, info.inputChannels());
  learning::saveModel(path.string(), net, info);
  return path.string();
}

/// Arg 0: raw intensity (the baseline), 1: intensity ranked within the scan.
void BM_NetworkInput(benchmark::State& state) {
  const learning::Normalization normalization;
  const auto intensity = state.range(0) == 0 ? learning::IntensityEncoding::Raw
                                             : learning::IntensityEncoding::ScanRank;
  state.SetLabel(learning::toString(intensity));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        learning::makeInput(crowdScan(), 64, 2048, intensity, &normalization).image.data_ptr());
}
BENCHMARK(BM_NetworkInput)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Inference(benchmark::State& state) {
  const auto variant = static_cast<learning::Variant>(state.range(0));
  const learning::Predictor predictor(modelFile(variant));
  state.SetLabel(learning::toString(variant) + ", " + std::to_string(predictor.parameters()) +
                 " parameters");
  predictor.predict(crowdScan());  // first pass allocates
  for (auto _ : state) benchmark::DoNotOptimize(predictor.predict(crowdScan()).labels.data());
}
BENCHMARK(BM_Inference)
    ->Arg(static_cast<int>(learning::Variant::Tiny))
    ->Arg(static_cast<int>(learning::Variant::Small))
    ->Arg(static_cast<int>(learning::Variant::Full))
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// The small network with (Arg 1) and without (Arg 0, the baseline) the k-NN vote after it.
void BM_InferenceKnnVote(benchmark::State& state) {
  learning::PredictorOptions options;
  options.knn = state.range(0) != 0;
  const learning::Predictor predictor(modelFile(learning::Variant::Small), options);
  predictor.predict(crowdScan());  // first pass allocates
  for (auto _ : state) benchmark::DoNotOptimize(predictor.predict(crowdScan()).labels.data());
}
BENCHMARK(BM_InferenceKnnVote)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("knn")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// Made-up network output for a scan: some points moving, most static.
void syntheticPrediction(std::size_t n, std::vector<std::uint8_t>& probability, Labels& labels) {
  const int static_up_to = learning::staticUpTo(0.5f);
  probability.resize(n);
  labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    probability[i] = static_cast<std::uint8_t>((i * 37) % 256 < 40 ? 230 : 20);
    labels[i] = label::make(probability[i] > static_up_to ? label::kMoving : label::kStatic);
  }
}

/// The temporal fusion after the network as infer runs it (the scan deskewed, then each point
/// fused with the nearest point of the scan before); its baseline is BM_InferenceKnnVote, the
/// network it follows. The crowd's scans in turn, each against the one fused before it.
void BM_TemporalFusion(benchmark::State& state) {
  const InMemorySequence& sequence = crowdSequence();
  learning::TemporalFusion fusion(sequence.sensor());
  std::size_t next = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Scan scan = sequence.readScan(next);
    next = (next + 1) % sequence.size();
    std::vector<std::uint8_t> probability;
    Labels labels;
    syntheticPrediction(scan.size(), probability, labels);
    state.ResumeTiming();
    deskew(scan, sequence.trajectory());
    fusion.fuse(scan, probability, labels, 0.5f);
    benchmark::DoNotOptimize(labels.data());
  }
}
BENCHMARK(BM_TemporalFusion)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// What fusing in both directions adds per scan, in infer's pass backwards: the scan deskewed
/// again, fused with the scan after it, and combined with its fusion forwards (baseline:
/// BM_TemporalFusion, the pass forwards).
void BM_TemporalFusionBackwards(benchmark::State& state) {
  const InMemorySequence& sequence = crowdSequence();
  learning::TemporalFusion fusion(sequence.sensor());
  std::size_t next = sequence.size() - 1;
  for (auto _ : state) {
    state.PauseTiming();
    Scan scan = sequence.readScan(next);
    next = (next + sequence.size() - 1) % sequence.size();
    std::vector<std::uint8_t> own;
    Labels labels;
    syntheticPrediction(scan.size(), own, labels);
    std::vector<std::uint8_t> forward = own, backward = own;  // the network's, in turn fused
    Labels backward_labels = labels;
    state.ResumeTiming();
    deskew(scan, sequence.trajectory());
    fusion.fuse(scan, backward, backward_labels, 0.5f);
    fusion.combineDirections(forward, own, labels, 0.5f);
    benchmark::DoNotOptimize(labels.data());
  }
}
BENCHMARK(BM_TemporalFusionBackwards)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// Args: how many earlier scans the last scan of the crowd is compared with (residuals of scans
/// taken in order, as infer does: each earlier scan read and deskewed once, kept), and the form
/// (0: the pixel, the baseline; 1: the span beside it; 2: both, two channels from one z-buffer).
void BM_SequenceResiduals(benchmark::State& state) {
  const InMemorySequence& sequence = crowdSequence();
  const std::vector<int> offsets = firstOffsets(state.range(0));
  const ResidualForm form = std::array{ResidualForm::Pixel, ResidualForm::Span,
                                       ResidualForm::PixelAndSpan}[state.range(1)];
  const std::size_t last = sequence.size() - 1;
  const Scan current = sequence.readScan(last);
  for (auto _ : state) {
    state.PauseTiming();
    SequenceResiduals residuals(sequence, offsets, form);
    for (std::size_t k = 0; k < last; ++k) residuals.of(k, sequence.readScan(k));  // kept
    state.ResumeTiming();
    benchmark::DoNotOptimize(residuals.of(last, current).data());
  }
}
BENCHMARK(BM_SequenceResiduals)
    ->ArgsProduct({{1, 3, 8}, {0, 1, 2}})
    ->ArgNames({"offsets", "form"})
    ->Unit(benchmark::kMillisecond);

/// The small network given the scan and Arg residual channels (computed beforehand; 0: the scan
/// alone, the baseline).
void BM_InferenceComparingScans(benchmark::State& state) {
  const std::vector<int> offsets = firstOffsets(state.range(0));
  const learning::Predictor predictor(modelFile(learning::Variant::Small, offsets));
  const InMemorySequence& sequence = crowdSequence();
  const std::size_t last = sequence.size() - 1;
  const Scan current = sequence.readScan(last);
  SequenceResiduals history(sequence, offsets, ResidualForm::Span);
  const RangeResiduals residuals = history.of(last, current);
  predictor.predict(current, residuals);  // first pass allocates
  for (auto _ : state)
    benchmark::DoNotOptimize(predictor.predict(current, residuals).labels.data());
}
BENCHMARK(BM_InferenceComparingScans)
    ->Arg(0)
    ->Arg(3)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// A batch of `size` crops of the scan's input, `columns` wide, and its (all static) targets.
struct Batch {
  torch::Tensor image, mask, target;
};
Batch cropBatch(int columns, int size = 3) {
  const learning::Normalization normalization;
  const auto in = learning::makeInput(crowdScan(), 64, 2048, learning::IntensityEncoding::ScanRank,
                                      &normalization);
  Batch b;
  b.image = in.image.narrow(-1, 0, columns).unsqueeze(0).repeat({size, 1, 1, 1}).contiguous();
  b.mask = in.mask.narrow(-1, 0, columns).unsqueeze(0).repeat({size, 1, 1, 1}).contiguous();
  b.target = torch::zeros({size, 64, columns}, torch::kLong);
  return b;
}

/// One training step as the trainer takes it: forward, loss (with the Lovász-softmax loss added
/// when asked), backward, Adam.
void trainStep(learning::MiniNet3D& net, torch::optim::Adam& optimizer, const Batch& b,
               bool lovasz = false) {
  const torch::Tensor logits = net->forward(b.image, b.mask);
  torch::Tensor loss = torch::nn::functional::cross_entropy(logits, b.target);
  if (lovasz) loss = loss + learning::lovaszSoftmaxLoss(logits, b.target, learning::kIgnore);
  optimizer.zero_grad();
  loss.backward();
  optimizer.step();
}

void cropsPerSecond(benchmark::State& state) {
  state.counters["crops_per_s"] = benchmark::Counter(3.0 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}

/// Arguments: variant, crop columns.
void BM_TrainForwardOnly(benchmark::State& state) {
  learning::MiniNet3D net(static_cast<learning::Variant>(state.range(0)));
  net->train();
  const Batch b = cropBatch(static_cast<int>(state.range(1)));
  // The forward half of a training step: graph recorded, loss computed, no backward.
  auto forward = [&] {
    return torch::nn::functional::cross_entropy(net->forward(b.image, b.mask), b.target);
  };
  forward();  // first pass allocates and picks its kernels
  for (auto _ : state) benchmark::DoNotOptimize(forward().data_ptr());
  cropsPerSecond(state);
}

void BM_TrainStep(benchmark::State& state) {
  learning::MiniNet3D net(static_cast<learning::Variant>(state.range(0)));
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(3e-4));
  const Batch b = cropBatch(static_cast<int>(state.range(1)));
  auto step = [&] { trainStep(net, optimizer, b); };
  step();  // first pass allocates and picks its kernels
  for (auto _ : state) step();
  cropsPerSecond(state);
}

/// The trainer's batch assembly from a scan kept in memory (half-precision image and mask, int8
/// target, as the trainer stores them): 3 crops at random offsets around the sweep, converted
/// and stacked. Argument: crop columns. Against BM_TrainStep this is what a loader thread could
/// take off the training thread.
void assembleBatches(benchmark::State& state, bool by_roll) {
  const int columns = static_cast<int>(state.range(0));
  const learning::Normalization normalization;
  const auto in = learning::makeInput(crowdScan(), 64, 2048, learning::IntensityEncoding::ScanRank,
                                      &normalization);
  const torch::Tensor image = in.image.to(torch::kHalf), mask = in.mask.to(torch::kHalf);
  const torch::Tensor target = torch::zeros({64, 2048}, torch::kChar);
  std::int64_t offset = 0;
  for (auto _ : state) {
    std::vector<torch::Tensor> images, masks, targets;
    for (int b = 0; b < 3; ++b) {
      offset = (offset + 797) % 2048;
      auto crop = [&](const torch::Tensor& t) {
        return by_roll ? t.roll({-offset}, {-1}).narrow(-1, 0, columns)
                       : learning::wrappedCrop(t, offset, columns);
      };
      images.push_back(crop(image).to(torch::kFloat));
      masks.push_back(crop(mask).to(torch::kFloat));
      targets.push_back(crop(target).to(torch::kLong));
    }
    benchmark::DoNotOptimize(torch::stack(images).data_ptr());
    benchmark::DoNotOptimize(torch::stack(masks).data_ptr());
    benchmark::DoNotOptimize(torch::stack(targets).data_ptr());
  }
  cropsPerSecond(state);
}
/// The crop as the trainer takes it (the columns it needs, wrapping) and, the baseline, by
/// rolling the whole sweep first.
void BM_BatchAssembly(benchmark::State& state) {
  assembleBatches(state, false);
}
void BM_BatchAssemblyByRoll(benchmark::State& state) {
  assembleBatches(state, true);
}
BENCHMARK(BM_BatchAssembly)
    ->Arg(256)
    ->Arg(512)
    ->Arg(1024)
    ->ArgName("columns")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchAssemblyByRoll)
    ->Arg(256)
    ->Arg(512)
    ->Arg(1024)
    ->ArgName("columns")
    ->Unit(benchmark::kMillisecond);

/// The height jitter of three 512-column crops: argument 0 moves every z (shiftHeight), the
/// baseline; 1 re-projects each crop as the moved sensor sees it (viewFromHeight). Against
/// BM_TrainStep's tiny variant at 512 columns this is its share of a step.
void BM_HeightJitter(benchmark::State& state) {
  const bool reprojects = state.range(0) == 1;
  const auto in =
      learning::makeInput(crowdScan(), 64, 2048, learning::IntensityEncoding::ScanRank, nullptr);
  const learning::Normalization normalization = learning::estimateNormalization({in});
  const auto normalized = learning::makeInput(
      crowdScan(), 64, 2048, learning::IntensityEncoding::ScanRank, &normalization);
  const torch::Tensor target = torch::zeros({64, 2048}, torch::kLong);
  std::int64_t offset = 0;
  float dz = 0.25f;
  for (auto _ : state) {
    for (int b = 0; b < 3; ++b) {
      offset = (offset + 797) % 2048;
      dz = -dz;
      torch::Tensor image = learning::wrappedCrop(normalized.image, offset, 512).clone();
      torch::Tensor mask = learning::wrappedCrop(normalized.mask, offset, 512).clone();
      torch::Tensor crop_target = learning::wrappedCrop(target, offset, 512).clone();
      if (reprojects)
        learning::viewFromHeight(image, mask, crop_target, dz, normalization);
      else
        learning::shiftHeight(image, mask, dz, normalization);
      benchmark::DoNotOptimize(image.data_ptr());
    }
  }
  cropsPerSecond(state);
}
BENCHMARK(BM_HeightJitter)->Arg(0)->Arg(1)->ArgName("reprojects")->Unit(benchmark::kMillisecond);

void trainArguments(benchmark::internal::Benchmark* b) {
  for (const auto variant : {learning::Variant::Tiny, learning::Variant::Small})
    for (const int columns : {256, 512, 1024}) b->Args({static_cast<int>(variant), columns});
  b->ArgNames({"variant", "columns"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_TrainForwardOnly)->Apply(trainArguments);
BENCHMARK(BM_TrainStep)->Apply(trainArguments);

/// The tiny variant's training step at 512 columns with cross-entropy alone (argument 0, the
/// baseline) and with the Lovász-softmax loss added (1): what its sorts cost. A twentieth of the
/// pixels is moving, as in a crowd.
void BM_TrainStepLoss(benchmark::State& state) {
  const bool lovasz = state.range(0) == 1;
  learning::MiniNet3D net(learning::Variant::Tiny);
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(1e-3));
  Batch b = cropBatch(512);
  b.target.narrow(-1, 0, 512 / 20).fill_(1);
  auto step = [&] { trainStep(net, optimizer, b, lovasz); };
  step();  // first pass allocates and picks its kernels
  for (auto _ : state) step();
  cropsPerSecond(state);
}
BENCHMARK(BM_TrainStepLoss)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("lovasz")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The tiny variant's training step for the crop and batch settings scripts/sweep-training
/// compares, as columns trained per second: at a fixed budget of columns per epoch this is the
/// machine's half of the time to an IoU (the sweep's epochs to it are the other). Arguments:
/// crop columns, batch.
void BM_TrainStepCropAndBatch(benchmark::State& state) {
  learning::MiniNet3D net(learning::Variant::Tiny);
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(1e-3));
  const int columns = static_cast<int>(state.range(0)), batch = static_cast<int>(state.range(1));
  const Batch b = cropBatch(columns, batch);
  trainStep(net, optimizer, b);  // first pass allocates and picks its kernels
  for (auto _ : state) trainStep(net, optimizer, b);
  state.counters["columns_per_s"] = benchmark::Counter(
      static_cast<double>(columns) * batch * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrainStepCropAndBatch)
    ->Args({512, 3})  // the paper's, the baseline
    ->Args({512, 1})
    ->Args({512, 8})
    ->Args({256, 3})
    ->Args({256, 6})
    ->Args({256, 12})
    ->Args({1024, 2})
    ->ArgNames({"columns", "batch"})
    ->Unit(benchmark::kMillisecond);

/// The small variant's step at 512 columns on 1 and on every core (the trainer uses every core),
/// with libtorch's oneDNN (MKL-DNN) convolutions on and off. Arguments: threads (0: every core),
/// oneDNN.
void BM_TrainStepThreadsAndOneDnn(benchmark::State& state) {
  const int before_threads = torch::get_num_threads();
  const bool before_onednn = at::globalContext().userEnabledMkldnn();
  torch::set_num_threads(resolveThreads(static_cast<int>(state.range(0))));
  at::globalContext().setUserEnabledMkldnn(state.range(1) != 0);
  learning::MiniNet3D net(learning::Variant::Small);
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(3e-4));
  const Batch b = cropBatch(512);
  auto step = [&] { trainStep(net, optimizer, b); };
  step();
  for (auto _ : state) step();
  cropsPerSecond(state);
  state.counters["threads"] = torch::get_num_threads();
  torch::set_num_threads(before_threads);
  at::globalContext().setUserEnabledMkldnn(before_onednn);
}
BENCHMARK(BM_TrainStepThreadsAndOneDnn)
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({0, 0})
    ->ArgNames({"threads", "onednn"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
