// The layers of the code, read from its includes: the core's folders depend only downwards
// (common -> geometry -> scan -> io/sim -> methods -> store -> pipeline), the methods never
// reach the store, and nothing in the core reaches Qt or the front ends.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = DYNALABEL_SOURCE_DIR;

// A folder may include folders of a lower rank only (equal ranks are peers: no includes between
// them, so no cycles).
const std::map<std::string, int> kRank = {
    {"common", 0},   {"jobs", 1},         {"geometry", 2},     {"scan", 3},       {"io", 4},
    {"sim", 5},      {"registration", 5}, {"segmentation", 5}, {"evaluation", 5}, {"tracking", 6},
    {"learning", 6}, {"odometry", 6},     {"occupancy", 7},    {"store", 8},      {"pipeline", 9}};

struct Include {
  fs::path file;
  std::string target;  // as written between the quotes or brackets
};

std::vector<Include> includesUnder(const fs::path& dir) {
  static const std::regex include_line(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<Include> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    std::ifstream in(entry.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, include_line)) out.push_back({entry.path(), m[1]});
  }
  return out;
}

std::string coreFolderOf(const fs::path& file) {
  return fs::relative(file, kSource / "core").begin()->string();
}

TEST(Architecture, CoreFoldersOnlyIncludeLowerLayers) {
  ASSERT_TRUE(fs::is_directory(kSource / "core"));
  std::size_t checked = 0;
  for (const auto& inc : includesUnder(kSource / "core")) {
    if (inc.target.rfind("core/", 0) != 0) continue;
    const std::string from = coreFolderOf(inc.file);
    const std::string to = fs::path(inc.target.substr(5)).begin()->string();
    if (from == to) continue;
    ASSERT_TRUE(kRank.count(from)) << "core/" << from << " has no layer in this test";
    ASSERT_TRUE(kRank.count(to)) << "core/" << to << " has no layer in this test";
    EXPECT_LT(kRank.at(to), kRank.at(from))
        << inc.file.lexically_relative(kSource) << " includes " << inc.target << ": core/" << from
        << " must not depend on core/" << to;
    ++checked;
  }
  EXPECT_GT(checked, 100u);  // the walk found the core's includes
}

TEST(Architecture, MethodsNeverReachTheStore) {
  for (const auto& inc : includesUnder(kSource / "core")) {
    const std::string from = coreFolderOf(inc.file);
    if (from == "store" || from == "pipeline") continue;
    EXPECT_NE(inc.target.rfind("core/store/", 0), 0u)
        << inc.file.lexically_relative(kSource) << " includes " << inc.target;
    EXPECT_NE(inc.target.rfind("core/pipeline/", 0), 0u)
        << inc.file.lexically_relative(kSource) << " includes " << inc.target;
  }
}

TEST(Architecture, TheCoreHasNoQtAndNoFrontEnd) {
  static const std::regex qt(R"(^Q[A-Za-z]+$|^Qt[A-Za-z]+/|^q[a-z]+\.h$|^vtk)");
  for (const auto& inc : includesUnder(kSource / "core")) {
    EXPECT_FALSE(std::regex_search(inc.target, qt))
        << inc.file.lexically_relative(kSource) << " includes " << inc.target;
    EXPECT_NE(inc.target.rfind("ui/", 0), 0u) << inc.file.lexically_relative(kSource);
    EXPECT_NE(inc.target.rfind("app/", 0), 0u) << inc.file.lexically_relative(kSource);
  }
}

}  // namespace
