// Project store speed on realistic labels (a simulated crowd scan, 64 x 2048 slots):
// storing a scan's labels (target <= 5 ms), journalling a 1,000-point edit (<= 2 ms), loading a
// scan's labels (<= 3 ms), an edit along a track over 100 scans and its undo (<= 1 s each). The
// baseline in the same run is encoding the labels alone. The blob size counter gives the
// project size for 12,000 scans.
#include <chrono>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "core/scan/sequence.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"
#include "core/store/label_codec.hpp"
#include "core/store/project.hpp"

namespace {
using namespace dynalabel;

/// Labels of one simulated OS1-64 crowd scan laid out like an organized Ouster cloud.
const Labels& realisticLabels() {
  static const Labels labels = [] {
    const auto world = sim::buildTown({sim::Scenario::Crowd, 3, 5.0, {}});
    const sim::LidarSimulator lidar(*world, SensorModel::os1_64(), sim::LidarNoise{}, 3);
    const auto s = lidar.simulate(10, 1.1);
    Labels out(64 * 2048, label::make(label::kUnlabeled));
    for (std::size_t i = 0; i < s.scan.size(); ++i)
      out[s.scan.ring[i] * 2048u + s.scan.column[i]] = s.labels[i];
    return out;
  }();
  return labels;
}

struct BenchProject {
  std::string path = "/tmp/dynalabel-bench-" + std::to_string(::getpid()) + ".dlproj";
  std::unique_ptr<store::Project> project;
  std::int64_t automatic = 0, manual = 0;
  explicit BenchProject(std::size_t scans = 1) {
    std::filesystem::remove(path);
    project = std::make_unique<store::Project>(path, store::Project::Mode::CreateOrOpen);
    std::vector<Scan> sweeps(scans);
    for (std::size_t i = 0; i < scans; ++i) {
      sweeps[i].resize(realisticLabels().size());
      sweeps[i].stamp_ns = static_cast<std::int64_t>(i) * 100'000'000;  // 10 Hz
    }
    InMemorySequence seq(SensorModel::os1_64(), sweeps);
    seq.setPath(path + ".seq");
    const auto id = project->addSequence(seq, "");
    automatic = project->createLabelSet(id, store::LabelSetKind::Auto, "auto", "", "{}");
    for (std::size_t i = 0; i < scans; ++i) project->storeLabels(automatic, i, realisticLabels());
    manual = project->createManualSet(automatic, "bench");
  }
  ~BenchProject() {
    project.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  }
};

void BM_EncodeLabels(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) bytes = store::encodeLabels(realisticLabels()).size();
  state.counters["blob_bytes"] = static_cast<double>(bytes);
  state.counters["MB_per_12000_scans"] = static_cast<double>(bytes) * 12000.0 / 1e6;
}
BENCHMARK(BM_EncodeLabels)->Unit(benchmark::kMillisecond);

void BM_StoreScanLabels(benchmark::State& state) {
  BenchProject b;
  std::size_t scan = 0;
  for (auto _ : state) b.project->storeLabels(b.automatic, scan++ % 64, realisticLabels());
}
BENCHMARK(BM_StoreScanLabels)->Unit(benchmark::kMillisecond);

void BM_JournalEdit1000Points(benchmark::State& state) {
  BenchProject b;
  std::vector<std::uint32_t> points(1000);
  std::uint16_t k = 0;
  for (auto _ : state) {
    for (std::uint32_t i = 0; i < 1000; ++i) points[i] = (i * 97u + k * 13u) % 131072u;
    b.project->applyEdit(b.manual, 0, points, {label::make(251, ++k)}, "bench", "brush");
  }
}
BENCHMARK(BM_JournalEdit1000Points)->Unit(benchmark::kMillisecond);

void BM_LoadScanLabels(benchmark::State& state) {
  BenchProject b;
  for (auto _ : state)
    benchmark::DoNotOptimize(b.project->loadLabels(b.manual, 0));  // through the parent
}
BENCHMARK(BM_LoadScanLabels)->Unit(benchmark::kMillisecond);

/// "Apply along the track" over 100 scans (a walker of ~400 points each) as one journalled step,
/// and its undo (targets: <= 1 s each).
void BM_TrackEdit100Scans(benchmark::State& state) {
  BenchProject b(100);
  std::uint16_t k = 0;
  double apply_s = 0.0, undo_s = 0.0;
  for (auto _ : state) {
    std::vector<store::ScanEdit> edits;
    for (std::size_t scan = 0; scan < 100; ++scan) {
      store::ScanEdit e{scan, {}, {label::make(251, ++k)}};
      for (std::uint32_t i = 0; i < 400; ++i) e.indices.push_back(50000u + 3u * i + scan);
      edits.push_back(std::move(e));
    }
    const auto t0 = std::chrono::steady_clock::now();
    b.project->applyEdits(b.manual, edits, "bench", "track");
    const auto t1 = std::chrono::steady_clock::now();
    b.project->undo(b.manual);
    const auto t2 = std::chrono::steady_clock::now();
    apply_s = std::chrono::duration<double>(t1 - t0).count();
    undo_s = std::chrono::duration<double>(t2 - t1).count();
  }
  state.counters["apply_s"] = apply_s;
  state.counters["undo_s"] = undo_s;
}
BENCHMARK(BM_TrackEdit100Scans)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
