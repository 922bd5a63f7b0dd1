// dynalabel-cli: the headless face of dynalabel. Every command prints progress on stderr and,
// with --json, one JSON object on stdout; bad input exits non-zero with a one-line reason.
#include <iostream>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dynalabel: automatic dynamic-object labels for LiDAR sequences", "dynalabel-cli"};
  app.set_version_flag("--version", std::string("dynalabel-cli ") + DYNALABEL_VERSION);
  app.require_subcommand(1);
  dynalabel::cli::addSimulateCommand(app);
  dynalabel::cli::addInfoCommand(app);
  dynalabel::cli::addLabelCommand(app);
  dynalabel::cli::addEvalCommand(app);
  dynalabel::cli::addImportCommand(app);
  dynalabel::cli::addExportCommand(app);
  dynalabel::cli::addTrainCommand(app);
  dynalabel::cli::addInferCommand(app);
  dynalabel::cli::addOdometryCommand(app);
  dynalabel::cli::addTrajEvalCommand(app);
  dynalabel::cli::addReportCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dynalabel::Cancelled&) {
    std::cerr << "dynalabel-cli: cancelled\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "dynalabel-cli: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
