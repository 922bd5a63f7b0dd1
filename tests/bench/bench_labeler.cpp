// Labeler speed on one core: both passes over a simulated 64 x 2048 crowd sequence, per scan
// (target <= 0.15 s). The baseline in the same run is reading and deskewing the scans alone,
// so the ratio shows what the method itself costs.
#include <benchmark/benchmark.h>

#include "core/geometry/deskew.hpp"
#include "core/occupancy/labeler.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

const InMemorySequence& crowdSequence() {
  static const auto sequence = [] {
    const auto world = sim::buildTown({sim::Scenario::Crowd, 1, 10.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < 30; ++i)
      scans.push_back(lidar.simulate(i, 0.1 * static_cast<double>(i + 1)).scan);
    return std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(scans));
  }();
  return *sequence;
}

void BM_ReadAndDeskew(benchmark::State& state) {
  const auto& seq = crowdSequence();
  std::size_t scans = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < seq.size(); ++i) {
      Scan s = seq.readScan(i);
      deskew(s, seq.trajectory());
      benchmark::DoNotOptimize(s.xyz.data());
    }
    scans += seq.size();
  }
  state.counters["s_per_scan"] = benchmark::Counter(
      static_cast<double>(scans), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ReadAndDeskew)->Unit(benchmark::kMillisecond);

void BM_LabelBothPasses(benchmark::State& state) {
  const auto& seq = crowdSequence();
  occupancy::LabelerConfig config;
  config.threads = static_cast<int>(state.range(0));
  std::size_t scans = 0;
  for (auto _ : state) {
    occupancy::Labeler labeler(seq, config);
    labeler.run({}, [](occupancy::LabeledScan&& s) { benchmark::DoNotOptimize(s.labels.data()); });
    scans += seq.size();
  }
  state.counters["s_per_scan"] = benchmark::Counter(
      static_cast<double>(scans), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LabelBothPasses)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
