// LOAM speed on one core for a simulated 64 x 2048 crowd sequence, per scan (target <= 100 ms,
// aim 50 ms): feature extraction alone, the whole standard odometry (scan-to-scan at every scan,
// scan-to-map at every 10th) and the dynamic-aware variant. The baseline in the same run is
// reading the scans alone.
#include <benchmark/benchmark.h>

#include "core/odometry/loam.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

struct CrowdSequence {
  std::unique_ptr<InMemorySequence> sequence;
  std::vector<std::vector<std::uint8_t>> dynamic;
};

const CrowdSequence& crowd() {
  static const CrowdSequence data = [] {
    const auto world = sim::buildTown({sim::Scenario::Crowd, 1, 10.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
    CrowdSequence out;
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < 30; ++i) {
      auto s = lidar.simulate(i, 0.1 * static_cast<double>(i + 1));
      std::vector<std::uint8_t> flags(s.labels.size());
      for (std::size_t k = 0; k < flags.size(); ++k)
        flags[k] = label::isMoving(s.labels[k]) ? 1 : 0;
      out.dynamic.push_back(std::move(flags));
      scans.push_back(std::move(s.scan));
    }
    out.sequence = std::make_unique<InMemorySequence>(SensorModel::os1_64(), std::move(scans));
    return out;
  }();
  return data;
}

void perScan(benchmark::State& state, std::size_t scans) {
  state.counters["s_per_scan"] = benchmark::Counter(
      static_cast<double>(scans), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReadScans(benchmark::State& state) {
  const auto& seq = *crowd().sequence;
  std::size_t scans = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < seq.size(); ++i)
      benchmark::DoNotOptimize(seq.readScan(i).xyz.data());
    scans += seq.size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_ReadScans)->Unit(benchmark::kMillisecond);

void BM_ExtractFeatures(benchmark::State& state) {
  const auto& seq = *crowd().sequence;
  std::size_t scans = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < seq.size(); ++i)
      benchmark::DoNotOptimize(odometry::extractFeatures(seq.readScan(i), {}).less_flat.size());
    scans += seq.size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_ExtractFeatures)->Unit(benchmark::kMillisecond);

// Arg 0: standard LOAM, 1: dynamic-aware with the ground-truth flags.
void BM_LoamOdometryAndMapping(benchmark::State& state) {
  const auto& data = crowd();
  const bool aware = state.range(0) == 1;
  std::size_t scans = 0;
  for (auto _ : state) {
    odometry::Loam loam;
    for (std::size_t i = 0; i < data.sequence->size(); ++i)
      benchmark::DoNotOptimize(
          loam.process(data.sequence->readScan(i), aware ? &data.dynamic[i] : nullptr).pose.data());
    scans += data.sequence->size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_LoamOdometryAndMapping)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
