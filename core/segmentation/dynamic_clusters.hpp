#pragma once
// The paper's two-stage clustering and cluster validation: candidate points (ground and ceiling
// removed) are clustered in 3D; clusters wider than a minimum diameter seed range-image
// clusters in the full cloud; a cluster is dynamic when enough of its points are candidates.
#include <cstdint>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/segmentation/ground_removal.hpp"

namespace dynalabel::segmentation {

/// Per-point diagnostics, also shown in the GUI.
namespace flag {
inline constexpr std::uint8_t kCandidate = 1;  ///< candidate after ground removal
inline constexpr std::uint8_t kGround = 2;
inline constexpr std::uint8_t kCeiling = 4;
inline constexpr std::uint8_t kSeed = 8;       ///< in a seed cluster of the first stage
inline constexpr std::uint8_t kRejected = 16;  ///< in a grown cluster that failed validation
inline constexpr std::uint8_t kDynamic = 32;
inline constexpr std::uint8_t kTracked = 64;  ///< moving through a track, not a validation
}  // namespace flag

struct DynamicSegmentation {
  std::vector<std::uint8_t> flags;   ///< per point
  std::vector<std::int32_t> object;  ///< per point: dynamic object id (0-based) or -1
  std::size_t objects = 0;
  std::size_t rejected_clusters = 0;
  /// Per point: may belong to an object (in range; ground only where a candidate) ...
  std::vector<std::uint8_t> usable;
  /// ... and is ground or ceiling, which joins an object's border but does not extend it.
  std::vector<std::uint8_t> no_growth;

  /// The points of each dynamic object.
  std::vector<std::vector<std::int32_t>> objectPoints() const;
};

DynamicSegmentation segmentDynamicObjects(const occupancy::PreparedScan& scan,
                                          const std::vector<std::uint8_t>& candidates,
                                          const std::vector<Surface>& surface,
                                          const occupancy::LabelerConfig& config);

}  // namespace dynalabel::segmentation
