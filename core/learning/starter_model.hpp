#pragma once
// The starter model that ships with dynalabel (models/starter-tiny.pt, made by
// scripts/train-starter-model): `infer` runs it when no model is named, and fine-tuning can start
// from it ("--init-from starter").
#include <filesystem>
#include <string>

namespace dynalabel::learning {

inline constexpr const char* kStarterModelName = "starter";

/// Where the starter model is: $DYNALABEL_STARTER_MODEL, else beside an installed executable
/// (<exe_dir>/../share/dynalabel/models), else the source tree this build came from. Throws Error
/// naming the places looked in when it is in none.
std::filesystem::path findStarterModel(const std::filesystem::path& executable_dir);

/// `name` itself, or the starter model's path when `name` is "starter".
std::string resolveModel(const std::string& name, const std::filesystem::path& executable_dir);

}  // namespace dynalabel::learning
