// libFuzzer target: TUM trajectories. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::io::parseTumTrajectory(std::string_view(reinterpret_cast<const char*>(data), size),
                                      "t.tum");
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
