#include "core/learning/starter_model.hpp"

#include <cstdlib>
#include <vector>

#include "core/common/error.hpp"

namespace dynalabel::learning {

std::filesystem::path findStarterModel(const std::filesystem::path& executable_dir,
                                       bool compares_scans) {
  const char* const kFile = compares_scans ? "starter-tiny-compare.pt" : "starter-tiny.pt";
  std::vector<std::filesystem::path> places;
  if (const char* env = std::getenv("DYNALABEL_STARTER_MODELS"))
    places.push_back(std::filesystem::path(env) / kFile);
  places.push_back(executable_dir / ".." / "share" / "dynalabel" / "models" / kFile);
  places.push_back(std::filesystem::path(DYNALABEL_SOURCE_MODELS) / kFile);
  std::string tried;
  for (const auto& p : places) {
    if (std::filesystem::is_regular_file(p)) return p.lexically_normal();
    tried += (tried.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  fail("the starter model is not installed (looked in " + tried + ")");
}

std::string resolveModel(const std::string& name, const std::filesystem::path& executable_dir,
                         bool compares_scans) {
  return name == kStarterModelName ? findStarterModel(executable_dir, compares_scans).string()
                                   : name;
}

}  // namespace dynalabel::learning
