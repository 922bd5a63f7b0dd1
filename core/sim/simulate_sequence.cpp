#include "core/sim/simulate_sequence.hpp"

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/parallel.hpp"
#include "core/io/doals_indices.hpp"
#include "core/io/rosbag/doals_bag.hpp"
#include "core/io/semantic_kitti.hpp"

namespace dynalabel::sim {
namespace fs = std::filesystem;

OutputFormat parseOutputFormat(const std::string& name) {
  if (name == "semantic-kitti" || name == "semantickitti") return OutputFormat::SemanticKitti;
  if (name == "doals-bag" || name == "bag") return OutputFormat::DoalsBag;
  fail("unknown output format '" + name + "' (expected semantic-kitti or doals-bag)");
}

SimulationSummary simulateSequence(const SimulationConfig& config, const fs::path& out,
                                   const jobs::JobContext& context) {
  const SensorModel* sensor = SensorModel::byName(config.sensor);
  if (!sensor) fail("unknown sensor '" + config.sensor + "' (expected os1-64 or hdl-64)");
  if (config.scans == 0) fail("--scans must be at least 1");
  if (config.format == OutputFormat::DoalsBag && sensor->column0_time_s != 0.0)
    fail("doals-bag output needs an Ouster sensor (os1-64)");
  const double period = sensor->period_s;
  TownConfig town{config.scenario, config.seed, static_cast<double>(config.scans) * period + 1.0,
                  config.population};
  const auto world = buildTown(town);
  const LidarSimulator simulator(*world, *sensor, config.noise, config.seed);
  // Stamps start at one sweep so that KITTI-style mid-sweep times stay positive.
  auto stamp_of = [&](std::size_t i) { return period * static_cast<double>(i + 1); };

  fs::create_directories(out);
  SimulationSummary summary;
  summary.scans = config.scans;
  const int threads = resolveThreads(config.threads);
  const std::size_t batch = static_cast<std::size_t>(threads) * 2;

  std::unique_ptr<io::SemanticKittiWriter> kitti;
  std::unique_ptr<io::DoalsBagWriter> bag;
  io::DoalsIndices indices;
  fs::path sequence_dir = out / "sequences" / "00";
  if (config.format == OutputFormat::SemanticKitti) {
    kitti = std::make_unique<io::SemanticKittiWriter>(sequence_dir, sensor->name,
                                                      io::SemanticKittiWriter::Options{});
    summary.sequence_path = sequence_dir.string();
  } else {
    bag = std::make_unique<io::DoalsBagWriter>(out / "sim.bag", *sensor);
    summary.sequence_path = (out / "sim.bag").string();
  }

  for (std::size_t start = 0; start < config.scans; start += batch) {
    context.throwIfCancelled();
    const std::size_t count = std::min(batch, config.scans - start);
    std::vector<SimulatedScan> scans(count);
    parallelFor(count, threads, [&](std::size_t k) {
      scans[k] = simulator.simulate(start + k, stamp_of(start + k));
      if (kitti) kitti->writeScan(start + k, scans[k].scan, &scans[k].labels);
    });
    for (std::size_t k = 0; k < count; ++k) {
      const SimulatedScan& s = scans[k];
      summary.points += s.scan.size();
      for (Label l : s.labels) {
        summary.moving_points += label::isMoving(l) ? 1 : 0;
        summary.standing_person_points += label::classOf(l) == label::kPerson ? 1 : 0;
      }
      if (bag) {
        const auto bag_index = bag->writeScan(s.scan);
        std::vector<std::uint32_t> dynamic;
        for (std::size_t i = 0; i < s.labels.size(); ++i)
          if (label::isMoving(s.labels[i])) dynamic.push_back(bag_index[i]);
        std::sort(dynamic.begin(), dynamic.end());
        indices[s.scan.stamp_ns] = std::move(dynamic);
      }
    }
    context.report("simulate", start + count, config.scans);
  }
  if (kitti) kitti->finish();
  if (bag) {
    bag->close();
    writeFileAtomically(out / "indices.csv", io::formatDoalsIndices(indices));
  }
  nlohmann::json meta = {
      {"scenario", toString(config.scenario)},
      {"seed", config.seed},
      {"scans", config.scans},
      {"sensor", sensor->name},
      {"range_sigma_m", config.noise.range_sigma_m},
      {"dropout", config.noise.dropout},
      {"actors", world->actors.size()},
      {"population",
       {{"walker_speed_mps",
         {config.population.walker_speed_min_mps, config.population.walker_speed_max_mps}},
        {"person_height_m",
         {config.population.person_height_min_m, config.population.person_height_max_m}},
        {"starter_fraction", config.population.starter_fraction},
        {"sensor_height_m", config.population.sensor_height_m},
        {"vehicle_speed_mps", config.population.vehicle_speed_mps},
        {"walls_beside_path", config.population.walls_beside_path}}}};
  writeFileAtomically(out / "simulation.json", meta.dump(2) + "\n");
  return summary;
}

}  // namespace dynalabel::sim
