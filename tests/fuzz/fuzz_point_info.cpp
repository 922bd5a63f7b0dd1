// libFuzzer target: point_info side-car files. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/kitti_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::Scan scan;
    scan.resize(size / 8 + (size % 3 == 0 ? 0 : 1));
    dynalabel::io::parsePointInfo(data, size, "point_info.bin", scan);
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
