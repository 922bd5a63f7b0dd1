// libFuzzer target: DOALS indices.csv. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/io/doals_indices.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::io::parseDoalsIndices(std::string_view(reinterpret_cast<const char*>(data), size),
                                     "indices.csv");
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
