// libFuzzer target: label class tables. Bad input must raise dynalabel::Error, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.hpp"
#include "core/scan/label_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dynalabel::LabelTable::fromYaml(std::string_view(reinterpret_cast<const char*>(data), size),
                                    "labels.yaml");
  } catch (const dynalabel::Error&) {
  }
  return 0;
}
