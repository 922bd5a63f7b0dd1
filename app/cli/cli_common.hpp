#pragma once
// Shared pieces of the command-line tool: progress on stderr, JSON on stdout.
#include <chrono>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/jobs/job.hpp"

namespace dynalabel::cli {

/// Prints job progress to stderr (a rewritten line on a terminal, a line per 10 % otherwise)
/// and turns Ctrl-C / SIGTERM into a cancellation of the job while it lives.
class ProgressPrinter {
 public:
  /// `quiet` (--json) prints nothing on stderr, except the progress of `always_stage`.
  explicit ProgressPrinter(bool quiet = false, std::string always_stage = {});
  ~ProgressPrinter();
  jobs::JobContext context();

 private:
  void print(const jobs::Progress& p);
  bool quiet_;
  std::string always_stage_;
  bool tty_;
  jobs::CancelToken cancel_;
  std::string last_stage_;
  int last_decile_ = -1;
  bool line_open_ = false;
};

/// Prints `j` on stdout (one object, one line) when --json was given.
void printJson(const nlohmann::json& j);

double secondsSince(std::chrono::steady_clock::time_point start);

/// The folder of the running executable (to find files installed beside it).
std::filesystem::path executableDir();

// One registration function per command; each adds its subcommand and callback.
void addSimulateCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addLabelCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addImportCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);
void addInferCommand(CLI::App& app);
void addOdometryCommand(CLI::App& app);
void addTrajEvalCommand(CLI::App& app);
void addReportCommand(CLI::App& app);

}  // namespace dynalabel::cli
