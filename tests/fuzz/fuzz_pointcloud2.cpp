// libFuzzer target: PointCloud2 messages as read from DOALS bags. The bag container and message
// framing are rosbag_storage's; what dynalabel parses is the cloud: any field layout, sizes and
// steps, so the message is built from the input bytes field by field.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/common/error.hpp"
#include "core/io/rosbag/pointcloud2.hpp"
#include "core/scan/sensor_model.hpp"

namespace {

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  template <typename T>
  T take() {
    T v{};
    const std::size_t n = std::min(sizeof(T), size);
    std::memcpy(&v, data, n);
    data += n;
    size -= n;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  sensor_msgs::PointCloud2 msg;
  msg.width = in.take<std::uint16_t>();
  msg.height = in.take<std::uint8_t>();
  msg.point_step = in.take<std::uint8_t>();
  msg.row_step = in.take<std::uint16_t>();
  msg.is_bigendian = in.take<std::uint8_t>() & 1;
  const int fields = in.take<std::uint8_t>() % 8;
  static const char* const kNames[] = {"x", "y", "z", "intensity", "t", "ring", "label", "time"};
  for (int k = 0; k < fields; ++k) {
    sensor_msgs::PointField f;
    f.name = kNames[in.take<std::uint8_t>() % 8];
    f.offset = in.take<std::uint8_t>();
    f.datatype = in.take<std::uint8_t>() % 10;
    f.count = in.take<std::uint8_t>() % 4;
    msg.fields.push_back(f);
  }
  msg.data.assign(in.data, in.data + in.size);
  try {
    auto points = dynalabel::io::decodePointCloud2(msg, "fuzz.bag");
    dynalabel::io::completeImageCoordinates(points, dynalabel::SensorModel::os1_64(), msg.height,
                                            msg.width);
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
