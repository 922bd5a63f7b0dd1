#pragma once
// Ground and ceiling detection (the paper's extension of Bogoslavskyi et al.): a RANSAC plane
// fitted to the points whose elevation angle to their range-image neighbour below is small,
// whose inliers seed a region growing over the range image along walkable slopes.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scan/range_image.hpp"

namespace dynalabel::segmentation {

enum class Surface : std::uint8_t { None = 0, Ground = 1, Ceiling = 2 };

/// Ground and ceiling parameters; the defaults are the paper's (the labeller's config carries
/// the same ones, see LabelerConfig::groundParams).
struct GroundParams {
  double candidate_max_angle_deg = 30.0;
  double ransac_threshold_m = 0.25;
  int ransac_iterations = 100;
  double max_slope_deg = 10.0;
  double ceiling_min_height_m = 0.0;     ///< above the ground plane, measured under the sensor
  double ceiling_min_azimuth_deg = 0.0;  ///< azimuth range the ceiling's RANSAC inliers span
  std::uint64_t seed = 0;                ///< RANSAC randomness, fixed per scan for determinism
  /// (Added, not the paper's) the growth keeps within the slope over the distance from the
  /// sensor of the RANSAC plane, so it cannot climb a depth jump between rings.
  bool growth_keeps_to_plane = true;
};

/// `points` in a gravity-aligned frame (z up), `origin` the sensor position in it; only points
/// with `use` set take part. Returns one Surface per point.
std::vector<Surface> detectGroundAndCeiling(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<std::uint8_t>& use,
                                            const RangeImage& image, const Eigen::Vector3f& origin,
                                            const GroundParams& params);

/// Elevation angle (degrees, 0..90) of each pixel to its nearest valid neighbour below in its
/// column (above for the bottom row); 90 where there is none or the pair spans a depth jump.
std::vector<float> elevationAngles(const std::vector<Eigen::Vector3f>& points,
                                   const RangeImage& image, const Eigen::Vector3f& origin);

}  // namespace dynalabel::segmentation
