#pragma once
// "Cluster pick": the connected object around a clicked point, by the same range-image
// segmentation the labeler uses (ground and ceiling join at the border but do not grow).
#include <cstdint>
#include <vector>

#include "ui/session/scan_cache.hpp"

namespace dynalabel::ui {

std::vector<std::uint32_t> pickCluster(const ScanData& data, const std::vector<std::uint8_t>& flags,
                                       std::uint32_t seed);

}  // namespace dynalabel::ui
