#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/sim/simulate_sequence.hpp"

namespace dynalabel::cli {

void addSimulateCommand(CLI::App& app) {
  struct Options {
    std::string out, scenario = "crowd", sensor = "os1-64", format = "semantic-kitti";
    std::size_t scans = 100;
    std::uint64_t seed = 1;
    int threads = 0;
    double noise = 0.02;
    std::string walker_speed, person_height;
    sim::PopulationConfig population;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate a LiDAR sequence with ground truth");
  cmd->add_option("--out", opt->out, "Output folder")->required();
  cmd->add_option("--scenario", opt->scenario,
                  "crowd, mixed, static (a town square), hall (indoors, with a ceiling) or drive "
                  "(a car down an avenue; use --sensor hdl-64)")
      ->capture_default_str();
  cmd->add_option("--scans", opt->scans, "Number of scans (10 Hz)")->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  cmd->add_option("--sensor", opt->sensor, "os1-64 or hdl-64")->capture_default_str();
  cmd->add_option("--format", opt->format, "semantic-kitti or doals-bag")->capture_default_str();
  cmd->add_option("--range-noise", opt->noise, "Range noise sigma in metres")
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  cmd->add_option("--walker-speed", opt->walker_speed, "Walking speeds MIN:MAX (m/s; 0.9:1.6)");
  cmd->add_option("--person-height", opt->person_height, "People's heights MIN:MAX (m; 1.55:1.92)");
  cmd->add_option("--starters", opt->population.starter_fraction,
                  "Share of walkers who stand 1-4 s before they walk off")
      ->capture_default_str();
  cmd->add_option("--sensor-height", opt->population.sensor_height_m,
                  "Sensor height above the ground (m; 0: the scenario's own)")
      ->capture_default_str();
  cmd->add_option("--vehicle-speed", opt->population.vehicle_speed_mps,
                  "Speed of the car carrying the sensor (drive, m/s)")
      ->capture_default_str();
  cmd->add_option("--walls-beside-path", opt->population.walls_beside_path,
                  "Walls the sensor walks past 0.7-1.5 m away (square and hall)")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "Print a JSON summary on stdout");
  cmd->callback([opt] {
    auto range = [](const std::string& text, const char* option, double& lo, double& hi) {
      if (text.empty()) return;
      const auto colon = text.find(':');
      try {
        lo = std::stod(text.substr(0, colon));
        hi = colon == std::string::npos ? lo : std::stod(text.substr(colon + 1));
      } catch (const std::exception&) {
        fail(std::string(option) + " needs MIN:MAX in metres or m/s, not '" + text + "'");
      }
      if (!(lo > 0.0 && hi >= lo)) fail(std::string(option) + " needs 0 < MIN <= MAX");
    };
    range(opt->walker_speed, "--walker-speed", opt->population.walker_speed_min_mps,
          opt->population.walker_speed_max_mps);
    range(opt->person_height, "--person-height", opt->population.person_height_min_m,
          opt->population.person_height_max_m);
    if (opt->population.starter_fraction < 0.0 || opt->population.starter_fraction > 1.0)
      fail("--starters needs a share between 0 and 1");
    if (opt->population.vehicle_speed_mps <= 0.0) fail("--vehicle-speed must be positive");
    if (opt->population.walls_beside_path < 0) fail("--walls-beside-path needs a count, 0 or more");
    sim::SimulationConfig config;
    config.scenario = sim::parseScenario(opt->scenario);
    config.seed = opt->seed;
    config.scans = opt->scans;
    config.sensor = opt->sensor;
    config.threads = opt->threads;
    config.noise.range_sigma_m = opt->noise;
    config.format = sim::parseOutputFormat(opt->format);
    config.population = opt->population;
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
