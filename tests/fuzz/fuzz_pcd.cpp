// libFuzzer target: PCD files (ascii, binary, binary_compressed). Bad input must raise
// dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/pcd.hpp"
#include "core/scan/sensor_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto cloud = dynalabel::io::parsePcd(data, size, "fuzz.pcd", 0);
    if (cloud.points.scan.size() < 200000)
      dynalabel::io::completeImageCoordinates(cloud.points, dynalabel::SensorModel::os1_64(),
                                              cloud.height, cloud.width);
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
