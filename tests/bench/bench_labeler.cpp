// Labeller speed on one core: both passes per 64 x 2048 scan (target <= 0.15 s), on a simulated
// hand-held crowd (OS1-64, the paper's 30 m) and a car-mounted drive (HDL-64 at 10 m/s, 50 m,
// the range chosen for car-mounted data). The baseline in the same run is reading and
// deskewing the scans alone, so the ratio shows what the method itself costs.
#include <benchmark/benchmark.h>

#include "core/occupancy/labeler.hpp"
#include "core/registration/trajectory_refinement.hpp"
#include "core/scan/deskew.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace {
using namespace dynalabel;

std::unique_ptr<InMemorySequence> simulated(sim::Scenario scenario, const SensorModel& sensor) {
  const auto world = sim::buildTown({scenario, 1, 10.0, {}});
  const sim::LidarSimulator lidar(*world, sensor, sim::LidarNoise{}, 1);
  std::vector<Scan> scans;
  for (std::size_t i = 0; i < 30; ++i)
    scans.push_back(lidar.simulate(i, 0.1 * static_cast<double>(i + 1)).scan);
  return std::make_unique<InMemorySequence>(sensor, std::move(scans));
}

/// Argument 0: the crowd; 1: the drive.
const InMemorySequence& sequence(std::int64_t which) {
  static const auto crowd = simulated(sim::Scenario::Crowd, SensorModel::os1_64());
  static const auto drive = simulated(sim::Scenario::Drive, SensorModel::hdl_64());
  return which == 0 ? *crowd : *drive;
}

void perScan(benchmark::State& state, std::size_t scans) {
  state.counters["s_per_scan"] = benchmark::Counter(
      static_cast<double>(scans), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReadAndDeskew(benchmark::State& state) {
  const auto& seq = sequence(state.range(0));
  std::size_t scans = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < seq.size(); ++i) {
      Scan s = seq.readScan(i);
      deskew(s, seq.trajectory());
      benchmark::DoNotOptimize(s.xyz.data());
    }
    scans += seq.size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_ReadAndDeskew)->ArgNames({"drive"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Arguments: sequence, threads, tracks (1 on, as by default; 0 the paper's method alone), the
/// free-space vote (1 as by default, 0 off: what the vote costs).
void BM_LabelBothPasses(benchmark::State& state) {
  const auto& seq = sequence(state.range(0));
  occupancy::LabelerConfig config;
  config.threads = static_cast<int>(state.range(1));
  config.tracks = state.range(2) != 0;
  if (state.range(3) == 0) config.free_space_hits_per_free = 0;
  config.refine_poses = "never";  // exact simulated poses: the check would only add its cost
  std::size_t scans = 0;
  for (auto _ : state) {
    occupancy::Labeler labeler(seq, config);
    labeler.run({}, [](occupancy::LabeledScan&& s) { benchmark::DoNotOptimize(s.labels.data()); });
    scans += seq.size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_LabelBothPasses)
    ->ArgNames({"drive", "threads", "tracks", "vote"})
    ->Args({0, 1, 1, 1})
    ->Args({0, 1, 1, 0})
    ->Args({1, 1, 1, 1})
    ->Args({1, 1, 1, 0})
    ->Args({1, 1, 0, 1})
    ->Args({1, 2, 1, 1})
    ->Unit(benchmark::kMillisecond);

/// Pose refinement as `infer` and the labeller's always mode run it (two rounds of ICP between
/// consecutive scans and the pose graph), on all cores; its baseline is BM_ReadAndDeskew, which
/// each round does twice per scan (a scan is a pair's target, then the next pair's source).
void BM_RefineTrajectory(benchmark::State& state) {
  const auto& seq = sequence(state.range(0));
  std::size_t scans = 0;
  for (auto _ : state) {
    registration::RefinementReport report;
    const Trajectory refined = registration::refineTrajectory(seq, {}, report);
    benchmark::DoNotOptimize(refined.poses().data());
    scans += seq.size();
  }
  perScan(state, scans);
}
BENCHMARK(BM_RefineTrajectory)->ArgNames({"drive"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
