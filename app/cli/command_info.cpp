#include <iostream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel::cli {

void addInfoCommand(CLI::App& app) {
  struct Options {
    std::string path;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a sequence: format, scans, sensor, poses, labels");
  cmd->add_option("path", opt->path, "Sequence (SemanticKITTI folder, PCD folder or .bag)")
      ->required();
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    const auto sequence = openSequence(opt->path);
    const SequenceInfo& info = sequence->info();
    const Scan first = sequence->readScan(0);
    nlohmann::json j = {{"path", info.path},
                        {"format", info.format},
                        {"sensor", info.sensor},
                        {"scans", info.scans},
                        {"points_first_scan", first.size()},
                        {"returns_first_scan", first.countReturns()},
                        {"has_poses", info.has_poses},
                        {"labelled_scans", info.labelled_scans},
                        {"image_coordinates", info.image_coordinates},
                        {"notes", info.notes}};
    // Every file, not just the first: a label run should not fail an hour in.
    const std::vector<std::string> problems = sequence->checkFiles();
    j["damaged_files"] = problems;
    if (!sequence->trajectory().empty()) {
      // Along the scans' own poses (the trajectory may reach a sweep beyond either end).
      const Trajectory& trajectory = sequence->trajectory();
      double length = 0.0;
      for (std::size_t i = 1; i < info.scans; ++i)
        length += (trajectory.at(sequence->stamp(i))->translation() -
                   trajectory.at(sequence->stamp(i - 1))->translation())
                      .norm();
      j["trajectory_length_m"] = length;
      j["duration_s"] =
          static_cast<double>(sequence->stamp(info.scans - 1) - sequence->stamp(0)) * 1e-9;
    }
    const auto failIfDamaged = [&] {
      if (!problems.empty())
        fail(std::to_string(problems.size()) + " damaged file(s), the first: " + problems.front());
    };
    if (opt->json) {
      printJson(j);
      failIfDamaged();
      return;
    }
    std::cout << "path:      " << info.path << "\nformat:    " << info.format
              << "\nsensor:    " << info.sensor << "\nscans:     " << info.scans
              << "\npoints:    " << first.size() << " in the first scan (" << first.countReturns()
              << " returns)\nposes:     " << (info.has_poses ? "yes" : "no")
              << "\nlabels:    " << info.labelled_scans
              << " scans\nrings from: " << info.image_coordinates << "\n";
    if (j.contains("trajectory_length_m"))
      std::cout << "trajectory: " << j["trajectory_length_m"].get<double>() << " m over "
                << j["duration_s"].get<double>() << " s\n";
    for (const auto& note : info.notes) std::cout << "note:      " << note << "\n";
    for (const auto& problem : problems) std::cout << "damaged:   " << problem << "\n";
    failIfDamaged();
  });
}

}  // namespace dynalabel::cli
