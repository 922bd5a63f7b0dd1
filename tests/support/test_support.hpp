#pragma once
// Helpers shared by the tests: temporary folders, the real KITTI data, running the CLI.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scan/scan.hpp"

namespace dynalabel::test {

/// A fresh folder under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// The real KITTI sequence folder (sequences/00), or empty when the data is not present.
std::filesystem::path kittiSequence();
/// A folder of the real data in ../shared/data (or $DYNALABEL_SHARED_DATA), e.g.
/// "semantickitti-clips/sequences/04", or empty when it is not there.
std::filesystem::path sharedData(const std::string& relative);
/// Under CI (CI=true) missing real data fails a test; elsewhere it skips it.
bool sharedDataRequired();

/// Skips the test when `path` is empty, or fails it under CI.
#define DYNALABEL_NEED_SHARED_DATA(path)                                       \
  do {                                                                         \
    if (!(path).empty()) break;                                                \
    if (::dynalabel::test::sharedDataRequired())                               \
      FAIL() << "real data missing under CI (../shared/data, see the README)"; \
    GTEST_SKIP() << "real data not found (../shared/data)";                    \
  } while (false)

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);
void writeText(const std::filesystem::path& path, const std::string& text);
/// The whole file as text (empty when it cannot be read).
std::string readText(const std::filesystem::path& path);

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};
/// Runs dynalabel-cli with the given arguments (shell-quoted here).
CommandResult runCli(const std::vector<std::string>& args);
/// Runs dynalabel-cli with `--json` among `args`, expects success (a test failure otherwise)
/// and returns the parsed stdout (empty on failure).
nlohmann::json runJson(const std::vector<std::string>& args);

/// A small scan with every per-point array filled, for format round trips.
Scan makeTestScan(std::size_t n, std::uint64_t seed);

}  // namespace dynalabel::test
