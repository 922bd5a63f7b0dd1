#pragma once
// "Cluster pick": the connected object around a clicked point, by the same range-image
// segmentation the labeler uses (ground and ceiling join at the border but do not grow), with
// the labeler's parameters (the segmentation angle, and ground removal where the shown set has
// no labeler diagnostics).
#include <cstdint>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "ui/session/scan_cache.hpp"

namespace dynalabel::ui {

std::vector<std::uint32_t> pickCluster(const ScanData& data, const std::vector<std::uint8_t>& flags,
                                       std::uint32_t seed, const occupancy::LabelerConfig& config);

}  // namespace dynalabel::ui
