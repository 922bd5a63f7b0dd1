#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/sim/simulate_sequence.hpp"

namespace dynalabel::cli {

void addSimulateCommand(CLI::App& app) {
  struct Options {
    std::string out, scenario = "crowd", sensor = "os1-64", format = "semantic-kitti";
    std::size_t scans = 100;
    std::uint64_t seed = 1;
    int threads = 0;
    double noise = 0.02;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate a LiDAR sequence with ground truth");
  cmd->add_option("--out", opt->out, "Output folder")->required();
  cmd->add_option("--scenario", opt->scenario, "crowd, mixed or static")->capture_default_str();
  cmd->add_option("--scans", opt->scans, "Number of scans (10 Hz)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  cmd->add_option("--sensor", opt->sensor, "os1-64 or hdl-64")->capture_default_str();
  cmd->add_option("--format", opt->format, "semantic-kitti or doals-bag")->capture_default_str();
  cmd->add_option("--range-noise", opt->noise, "Range noise sigma in metres")
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print a JSON summary on stdout");
  cmd->callback([opt] {
    sim::SimulationConfig config;
    config.scenario = sim::parseScenario(opt->scenario);
    config.seed = opt->seed;
    config.scans = opt->scans;
    config.sensor = opt->sensor;
    config.threads = opt->threads;
    config.noise.range_sigma_m = opt->noise;
    config.format = sim::parseOutputFormat(opt->format);
    const auto start = std::chrono::steady_clock::now();
    sim::SimulationSummary summary;
    {
      ProgressPrinter progress(opt->json);
      summary = sim::simulateSequence(config, opt->out, progress.context());
    }
    const double seconds = secondsSince(start);
    if (opt->json) {
      printJson({{"sequence", summary.sequence_path},
                 {"scans", summary.scans},
                 {"points", summary.points},
                 {"moving_points", summary.moving_points},
                 {"standing_person_points", summary.standing_person_points},
                 {"seconds", seconds},
                 {"seconds_per_scan", seconds / static_cast<double>(summary.scans)}});
    } else {
      std::cerr << "wrote " << summary.scans << " scans to " << summary.sequence_path << " ("
                << summary.moving_points << " of " << summary.points << " points moving)\n";
    }
  });
}

}  // namespace dynalabel::cli
