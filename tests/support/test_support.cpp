#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace dynalabel::test {
namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "dynalabel-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

fs::path kittiSequence() {
  const fs::path p = sharedData("kitti00-first6/sequences/00");
  return !p.empty() && fs::exists(p / "velodyne") ? p : fs::path();
}

fs::path sharedData(const std::string& relative) {
  const char* env = std::getenv("DYNALABEL_SHARED_DATA");
  const fs::path p = fs::path(env ? env : DYNALABEL_SHARED_DATA) / relative;
  return fs::exists(p) ? p : fs::path();
}

bool sharedDataRequired() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

void writeBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CommandResult runCli(const std::vector<std::string>& args) {
  TempDir tmp;
  std::string cmd = quote(DYNALABEL_CLI);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote((tmp / "out").string()) + " 2>" + quote((tmp / "err").string());
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readText(tmp / "out");
  r.err = readText(tmp / "err");
  return r;
}

nlohmann::json runJson(const std::vector<std::string>& args) {
  const auto r = runCli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

Scan makeTestScan(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  Scan s;
  s.resize(n);
  s.stamp_ns = 1'000'000'000LL + static_cast<std::int64_t>(seed) * 100'000'000LL;
  for (std::size_t i = 0; i < n; ++i) {
    s.xyz[i] = {u(rng), u(rng), 0.1f * u(rng)};
    s.intensity[i] = std::abs(u(rng)) * 10.0f;
    s.time[i] = 0.1f * static_cast<float>(i) / static_cast<float>(n);
    s.ring[i] = static_cast<std::uint16_t>(i % 64);
    s.column[i] = static_cast<std::uint16_t>((i / 64) % 2048);
  }
  return s;
}

}  // namespace dynalabel::test
