#include "ui/views/cluster_pick.hpp"

#include "core/segmentation/ground_removal.hpp"
#include "core/segmentation/point_flags.hpp"
#include "core/segmentation/range_image_clustering.hpp"

namespace dynalabel::ui {

std::vector<std::uint32_t> pickCluster(const ScanData& data, const std::vector<std::uint8_t>& flags,
                                       std::uint32_t seed, const occupancy::LabelerConfig& config) {
  const Scan& s = data.scan;
  const std::size_t n = s.size();
  std::vector<float> range(n);
  std::vector<std::uint8_t> usable(n), no_growth(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    range[i] = s.range(i);
    usable[i] = range[i] > 0.1f;
  }
  if (flags.size() == n) {
    for (std::size_t i = 0; i < n; ++i)
      no_growth[i] =
          (flags[i] & (segmentation::flag::kGround | segmentation::flag::kCeiling)) ? 1 : 0;
  } else {
    // No labeler diagnostics for this set: find ground and ceiling here.
    const auto surface = segmentation::detectGroundAndCeiling(data.world, usable, data.image,
                                                              data.sensor, config.groundParams(0));
    for (std::size_t i = 0; i < n; ++i) no_growth[i] = surface[i] != segmentation::Surface::None;
  }
  const auto cluster = segmentation::growClustersFromSeeds(
      s.xyz, range, data.image, usable, no_growth, {static_cast<std::int32_t>(seed)},
      static_cast<float>(config.segmentation_angle_deg), s.ring, s.column);
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < n; ++i)
    if (cluster[i] == 0) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

}  // namespace dynalabel::ui
