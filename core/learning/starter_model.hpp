#pragma once
// The starter models that ship with dynalabel, both made by scripts/train-starter-model:
// models/starter-tiny-compare.pt compares each scan with the 1st, 3rd and 5th before it (range
// residuals, see range_residual.hpp) and needs poses; models/starter-tiny.pt sees each scan alone.
// `infer` runs the comparing one when no model is named and the sequence has poses, the other one
// when it has none; fine-tuning starts from either ("--init-from starter").
#include <filesystem>
#include <string>

namespace dynalabel::learning {

inline constexpr const char* kStarterModelName = "starter";

/// Where a starter model is: in the folder $DYNALABEL_STARTER_MODELS, else beside an installed
/// executable (<exe_dir>/../share/dynalabel/models), else in the source tree this build came
/// from. `compares_scans` picks the one with residual channels. Throws Error naming the places
/// looked in when it is in none.
std::filesystem::path findStarterModel(const std::filesystem::path& executable_dir,
                                       bool compares_scans);

/// `name` itself, or a starter model's path when `name` is "starter".
std::string resolveModel(const std::string& name, const std::filesystem::path& executable_dir,
                         bool compares_scans);

}  // namespace dynalabel::learning
