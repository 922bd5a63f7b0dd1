#pragma once
// Simulates a whole sequence and writes it to disk: the SemanticKITTI layout (with exact per-point
// ring/column/time) or a DOALS-style bag with indices.csv. Ground truth goes with it.
#include <filesystem>
#include <string>

#include "core/jobs/job.hpp"
#include "core/sim/lidar_simulator.hpp"
#include "core/sim/world.hpp"

namespace dynalabel::sim {

enum class OutputFormat { SemanticKitti, DoalsBag };
OutputFormat parseOutputFormat(const std::string& name);

struct SimulationConfig {
  Scenario scenario = Scenario::Crowd;
  std::uint64_t seed = 1;
  std::size_t scans = 100;
  std::string sensor = "os1-64";
  LidarNoise noise;
  int threads = 0;  ///< 0: all cores
  OutputFormat format = OutputFormat::SemanticKitti;
  PopulationConfig population;
};

struct SimulationSummary {
  std::size_t scans = 0;
  std::size_t points = 0;
  std::size_t moving_points = 0;
  std::size_t standing_person_points = 0;
  std::string sequence_path;  ///< what to give `dynalabel-cli label`
};

/// Simulates scans 0..scans-1 at 10 Hz. For SemanticKITTI, `out` becomes a dataset root holding
/// sequences/00; for bags, out/sim.bag and out/indices.csv. Cancellable between scans.
SimulationSummary simulateSequence(const SimulationConfig& config, const std::filesystem::path& out,
                                   const jobs::JobContext& context = {});

}  // namespace dynalabel::sim
