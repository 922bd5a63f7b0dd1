#pragma once
// The paper's two-stage clustering and cluster validation: candidate points (ground and ceiling
// removed) are clustered in 3D; clusters wider than a minimum diameter seed range-image
// clusters in the full cloud; a cluster is dynamic when enough of its points are candidates.
#include <cstdint>
#include <vector>

#include "core/occupancy/labeler_config.hpp"
#include "core/occupancy/prepared_scan.hpp"
#include "core/segmentation/ground_removal.hpp"
#include "core/segmentation/point_flags.hpp"

namespace dynalabel::occupancy {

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

DynamicSegmentation segmentDynamicObjects(const PreparedScan& scan,
                                          const std::vector<std::uint8_t>& candidates,
                                          const std::vector<segmentation::Surface>& surface,
                                          const LabelerConfig& config);

}  // namespace dynalabel::occupancy
