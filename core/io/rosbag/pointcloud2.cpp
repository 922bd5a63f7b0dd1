#include "core/io/rosbag/pointcloud2.hpp"

#include <cmath>
#include <cstring>

#include <sensor_msgs/PointField.h>

#include "core/common/error.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel::io {
namespace {

ScalarType scalarTypeOf(std::uint8_t datatype, const std::string& field, const std::string& where) {
  switch (datatype) {
    case sensor_msgs::PointField::INT8:
      return ScalarType::I8;
    case sensor_msgs::PointField::UINT8:
      return ScalarType::U8;
    case sensor_msgs::PointField::INT16:
      return ScalarType::I16;
    case sensor_msgs::PointField::UINT16:
      return ScalarType::U16;
    case sensor_msgs::PointField::INT32:
      return ScalarType::I32;
    case sensor_msgs::PointField::UINT32:
      return ScalarType::U32;
    case sensor_msgs::PointField::FLOAT32:
      return ScalarType::F32;
    case sensor_msgs::PointField::FLOAT64:
      return ScalarType::F64;
    default:
      failInFile(where, "field '" + field + "' has unknown datatype " + std::to_string(datatype));
  }
}

void addField(sensor_msgs::PointCloud2& msg, const char* name, std::uint32_t offset,
              std::uint8_t type) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  msg.fields.push_back(f);
}

}  // namespace

DecodedPoints decodePointCloud2(const sensor_msgs::PointCloud2& msg, const std::string& where) {
  if (msg.is_bigendian) failInFile(where, "big-endian point clouds are not supported");
  PointLayout layout;
  layout.stride = msg.point_step;
  for (const auto& f : msg.fields)
    layout.fields.push_back({f.name, f.offset, scalarTypeOf(f.datatype, f.name, where),
                             std::max<std::size_t>(1, f.count)});
  const std::size_t width = msg.width, height = msg.height;
  if (height == 0 || width == 0) return decodePoints(msg.data.data(), 0, layout, 0, where);
  if (layout.stride == 0) failInFile(where, "point_step is 0");
  // 128-bit arithmetic: width, height and steps come from the file and may be anything.
  __extension__ using Wide = unsigned __int128;
  if (Wide{msg.row_step} < Wide{width} * layout.stride)
    failInFile(where, "row_step is smaller than width x point_step");
  if (Wide{msg.data.size()} < Wide{height - 1} * msg.row_step + Wide{width} * layout.stride)
    failInFile(where, "truncated: " + std::to_string(msg.data.size()) + " data bytes for " +
                          std::to_string(width) + " x " + std::to_string(height) + " points");
  std::vector<std::uint8_t> packed;
  const std::uint8_t* records = msg.data.data();
  if (height > 1 && msg.row_step != width * layout.stride) {  // drop row padding
    packed.resize(width * height * layout.stride);
    for (std::size_t r = 0; r < height; ++r)
      std::memcpy(packed.data() + r * width * layout.stride, msg.data.data() + r * msg.row_step,
                  width * layout.stride);
    records = packed.data();
  }
  const std::int64_t stamp = static_cast<std::int64_t>(msg.header.stamp.toNSec());
  return decodePoints(records, width * height, layout, stamp, where);
}

sensor_msgs::PointCloud2 encodeOusterCloud(const Scan& scan, const SensorModel& sensor,
                                           const std::string& frame_id) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp.fromNSec(static_cast<std::uint64_t>(scan.stamp_ns));
  msg.height = static_cast<std::uint32_t>(sensor.rings);
  msg.width = static_cast<std::uint32_t>(sensor.columns);
  msg.point_step = 48;
  msg.row_step = msg.point_step * msg.width;
  msg.is_bigendian = false;
  msg.is_dense = true;
  using PF = sensor_msgs::PointField;
  addField(msg, "x", 0, PF::FLOAT32);
  addField(msg, "y", 4, PF::FLOAT32);
  addField(msg, "z", 8, PF::FLOAT32);
  addField(msg, "intensity", 16, PF::FLOAT32);
  addField(msg, "t", 20, PF::UINT32);
  addField(msg, "reflectivity", 24, PF::UINT16);
  addField(msg, "ring", 26, PF::UINT8);
  addField(msg, "noise", 28, PF::UINT16);
  addField(msg, "range", 32, PF::UINT32);
  msg.data.assign(std::size_t{msg.row_step} * msg.height, 0);
  // Empty pixels still carry their ring and column time, as the driver's zero points do.
  for (int r = 0; r < sensor.rings; ++r) {
    for (int c = 0; c < sensor.columns; ++c) {
      std::uint8_t* p = msg.data.data() + (static_cast<std::size_t>(r) * sensor.columns + c) * 48;
      const auto t = static_cast<std::uint32_t>(
          std::llround(std::max(0.0, sensor.timeOfColumn(c) - sensor.column0_time_s) * 1e9));
      const auto ring = static_cast<std::uint8_t>(r);
      std::memcpy(p + 20, &t, 4);
      std::memcpy(p + 26, &ring, 1);
    }
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i) || scan.ring[i] >= sensor.rings || scan.column[i] >= sensor.columns)
      continue;
    std::uint8_t* p =
        msg.data.data() +
        (static_cast<std::size_t>(scan.ring[i]) * sensor.columns + scan.column[i]) * 48;
    std::memcpy(p, scan.xyz[i].data(), 12);
    std::memcpy(p + 16, &scan.intensity[i], 4);
    const auto t = static_cast<std::uint32_t>(std::llround(std::max(0.0f, scan.time[i]) * 1e9));
    std::memcpy(p + 20, &t, 4);
    const auto range_mm = static_cast<std::uint32_t>(std::lround(scan.range(i) * 1000.0f));
    std::memcpy(p + 32, &range_mm, 4);
  }
  return msg;
}

}  // namespace dynalabel::io
