#pragma once
// The 3D-MiniNet variants (C = 192 / 128 / 96 channels), kept apart from the network so that
// code choosing a variant does not need libtorch's headers.
#include <string>

namespace dynalabel::learning {

enum class Variant { Full, Small, Tiny };
Variant parseVariant(const std::string& name);
std::string toString(Variant variant);

}  // namespace dynalabel::learning
