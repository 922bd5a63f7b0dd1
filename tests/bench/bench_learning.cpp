// 3D-MiniNet inference per 64 x 2048 scan on this CPU, per variant (target for `small`:
// <= 100 ms, faster than the 10 Hz sensor). The baseline in the same run builds the network
// input alone (range image projection and normalization). Weights are untrained: the time of a
// forward pass does not depend on them.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "core/learning/predictor.hpp"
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

std::string modelFile(learning::Variant variant) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("dynalabel-bench-" + learning::toString(variant) + ".pt");
  learning::MiniNet3D net(variant);
  learning::ModelInfo info;
  info.variant = variant;
  learning::saveModel(path.string(), net, info);
  return path.string();
}

void BM_NetworkInput(benchmark::State& state) {
  const learning::Normalization normalization;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        learning::makeInput(crowdScan(), 64, 2048, &normalization).image.data_ptr());
}
BENCHMARK(BM_NetworkInput)->Unit(benchmark::kMillisecond);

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

}  // namespace
