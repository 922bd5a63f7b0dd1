#include "app/cli/cli_common.hpp"

#include <cstdio>
#include <iostream>

#include <csignal>

#include <unistd.h>

namespace dynalabel::cli {
namespace {
// Ctrl-C asks the running job to stop at its next check; what it wrote so far stays.
jobs::CancelToken* g_interrupt_token = nullptr;
extern "C" void onInterrupt(int) {
  if (g_interrupt_token) g_interrupt_token->cancel();
}
}  // namespace

ProgressPrinter::ProgressPrinter(bool quiet, std::string always_stage)
    : quiet_(quiet), always_stage_(std::move(always_stage)), tty_(::isatty(STDERR_FILENO) == 1) {
  g_interrupt_token = &cancel_;
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
}

ProgressPrinter::~ProgressPrinter() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  g_interrupt_token = nullptr;
  if (line_open_) std::fputc('\n', stderr);
}

jobs::JobContext ProgressPrinter::context() {
  return jobs::JobContext([this](const jobs::Progress& p) { print(p); }, cancel_);
}

void ProgressPrinter::print(const jobs::Progress& p) {
  if (quiet_) {
    if (p.stage != always_stage_) return;
    std::fprintf(stderr, "%s %zu/%zu: %s\n", p.stage.c_str(), p.done, p.total, p.message.c_str());
    return;
  }
  const int decile = p.total ? static_cast<int>(10 * p.done / p.total) : 0;
  if (tty_) {
    std::fprintf(stderr, "\r%s: %zu/%zu %s\033[K", p.stage.c_str(), p.done, p.total,
                 p.message.c_str());
    line_open_ = true;
    if (p.done == p.total) {
      std::fputc('\n', stderr);
      line_open_ = false;
    }
  } else if (p.stage != last_stage_ || decile != last_decile_) {
    std::fprintf(stderr, "%s: %zu/%zu %s\n", p.stage.c_str(), p.done, p.total, p.message.c_str());
  }
  last_stage_ = p.stage;
  last_decile_ = decile;
}

void printJson(const nlohmann::json& j) {
  std::cout << j.dump() << std::endl;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() : exe.parent_path();
}

}  // namespace dynalabel::cli
