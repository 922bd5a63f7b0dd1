#pragma once
// Ground and ceiling detection (the paper's extension of Bogoslavskyi et al.): a RANSAC plane
// fitted to the points whose elevation angle to their range-image neighbour below is small,
// whose inliers seed a region growing over the range image along walkable slopes.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/occupancy/labeler_config.hpp"
#include "core/scan/range_image.hpp"

namespace dynalabel::segmentation {

enum class Surface : std::uint8_t { None = 0, Ground = 1, Ceiling = 2 };

/// The ground and ceiling part of the labeler's config (defaults and meaning are its own).
struct GroundParams {
  double candidate_max_angle_deg;
  double ransac_threshold_m;
  int ransac_iterations;
  double max_slope_deg;
  double ceiling_min_height_m;     ///< above the ground plane, measured under the sensor
  double ceiling_min_azimuth_deg;  ///< azimuth range the ceiling's RANSAC inliers span
  std::uint64_t seed;              ///< RANSAC randomness, fixed per scan for determinism

  GroundParams() : GroundParams(occupancy::LabelerConfig{}, 0) {}
  GroundParams(const occupancy::LabelerConfig& config, std::uint64_t scan_seed)
      : candidate_max_angle_deg(config.ground_candidate_max_angle_deg),
        ransac_threshold_m(config.ground_ransac_threshold_m),
        ransac_iterations(config.ground_ransac_iterations),
        max_slope_deg(config.ground_max_slope_deg),
        ceiling_min_height_m(config.ceiling_min_height_m),
        ceiling_min_azimuth_deg(config.ceiling_min_azimuth_deg),
        seed(scan_seed) {}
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
