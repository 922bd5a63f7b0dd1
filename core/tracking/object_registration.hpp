#pragma once
// Where an object went between two scans: a search over horizontal shifts for the one that lays
// most of its points onto the new scan's points, refined by a translation-only ICP. Objects
// deform (legs swing) and show other sides as the sensor passes, so no rotation is estimated.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/cell_index.hpp"

namespace dynalabel::tracking {

/// Points on a grid of cells one radius wide, to find the nearest of them within that radius.
class PointHash {
 public:
  PointHash(const std::vector<Eigen::Vector3f>& world, const std::vector<std::int32_t>& points,
            const Eigen::Vector3f& shift, float radius);
  /// The nearest point within the radius of `q`.
  std::optional<Eigen::Vector3f> nearest(const Eigen::Vector3f& q) const;

 private:
  float radius2_;
  CellIndex index_;
  Eigen::Vector3f lo_, hi_;  ///< the points' box, widened by the radius
};

/// A total order of positions: tracks and samples follow it, not the order of points in a file.
bool lexicographic(const Eigen::Vector3f& a, const Eigen::Vector3f& b);

bool inBox(const Eigen::Vector3f& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);

/// How many points a shift or an overlap is measured on.
inline constexpr std::size_t kSamplePoints = 256;

/// At most `at_most` of `points`, evenly spread over their order by position (lexicographic).
std::vector<std::int32_t> sampleByPosition(const std::vector<Eigen::Vector3f>& world,
                                           const std::vector<std::int32_t>& points,
                                           std::size_t at_most);

/// Where `from` (indices into `from_world`; a few hundred decide a shift as well as thousands,
/// see sampleByPosition) went among `to` (into `to_world`): the best
/// horizontal shift within `reach` of `predicted` on a grid of `near`, refined by ICP with
/// correspondences within two and one `near`. `min_matches` ends the refinement early.
Eigen::Vector3f registerShift(const std::vector<Eigen::Vector3f>& from_world,
                              const std::vector<std::int32_t>& from,
                              const std::vector<Eigen::Vector3f>& to_world,
                              const std::vector<std::int32_t>& to, const Eigen::Vector3f& predicted,
                              float reach, float near, std::size_t min_matches);

}  // namespace dynalabel::tracking
