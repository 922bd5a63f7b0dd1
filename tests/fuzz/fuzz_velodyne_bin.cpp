// libFuzzer target: velodyne/*.bin scans. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/kitti_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::io::parseVelodyneBin(data, size, "fuzz.bin");
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
