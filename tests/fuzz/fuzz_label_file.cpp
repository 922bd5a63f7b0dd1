// libFuzzer target: labels/*.label files. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/kitti_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::io::parseLabelFile(data, size, "fuzz.label",
                                  size > 0 ? std::optional<std::size_t>(data[0]) : std::nullopt);
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
