// Simulator speed: one 64 x 2048 scan on one core (target: <= 1 s). The baseline in the same
// run is a bare ray cast of the static world without actors or noise.
#include <benchmark/benchmark.h>

#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

void BM_SimulateScan(benchmark::State& state) {
  const auto scenario = static_cast<sim::Scenario>(state.range(0));
  const auto world = sim::buildTown({scenario, 1, 30.0, {}});
  const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 1);
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    const auto out = lidar.simulate(k, 0.1 * static_cast<double>(k + 1));
    points += out.scan.size();
    ++k;
  }
  state.counters["points_per_scan"] = static_cast<double>(points) / static_cast<double>(k);
  state.SetLabel(sim::toString(scenario));
}
BENCHMARK(BM_SimulateScan)
    ->Arg(static_cast<int>(sim::Scenario::Static))
    ->Arg(static_cast<int>(sim::Scenario::Crowd))
    ->Arg(static_cast<int>(sim::Scenario::Mixed))
    ->Unit(benchmark::kMillisecond);

}  // namespace
