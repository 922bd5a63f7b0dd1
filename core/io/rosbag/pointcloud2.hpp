#pragma once
// sensor_msgs/PointCloud2 <-> Scan. The writer produces the Ouster OS1 driver's point layout
// (x, y, z, intensity, t, reflectivity, ring, noise, range; 48-byte points), organized 64 x 2048.
#include <string>

#include <sensor_msgs/PointCloud2.h>

#include "core/io/point_fields.hpp"

namespace dynalabel {
struct SensorModel;
}

namespace dynalabel::io {

/// Decodes a cloud's records. Throws Error for big-endian data, a truncated data array or a
/// layout without x/y/z. `where` names the bag and message for error messages.
DecodedPoints decodePointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& where);

/// Encodes a scan as an organized rows x columns Ouster cloud: each point goes to its
/// (ring, column) pixel; empty pixels are zero points, as the driver publishes them.
sensor_msgs::PointCloud2 encodeOusterCloud(const Scan& scan, const SensorModel& sensor,
                                           const std::string& frame_id);

}  // namespace dynalabel::io
