#pragma once
// Range-image segmentation of Bogoslavskyi & Stachniss: neighbouring pixels belong to one
// object when the angle beta between the farther beam and the line joining the two points is
// large (beta > threshold); depth jumps give small angles and separate objects.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/scan/range_image.hpp"

namespace dynalabel::segmentation {

/// Grows a cluster over the range image from each seed point not yet taken. `sensor_points`
/// are sensor-frame coordinates (for beam angles), `range` their ranges; points marked
/// `no_growth` (ground, ceiling) may join a cluster but do not extend it. Points that lost their
/// pixel to a closer point join the cluster of that pixel when beta says so.
/// Returns one cluster id per point (-1: none); cluster ids follow the seed order.
std::vector<std::int32_t> growClustersFromSeeds(
    const std::vector<Eigen::Vector3f>& sensor_points, const std::vector<float>& range,
    const RangeImage& image, const std::vector<std::uint8_t>& usable,
    const std::vector<std::uint8_t>& no_growth, const std::vector<std::int32_t>& seeds,
    float angle_threshold_deg, const std::vector<std::uint16_t>& ring,
    const std::vector<std::uint16_t>& column);

}  // namespace dynalabel::segmentation
