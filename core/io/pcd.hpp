#pragma once
// PCD files (PCL's format, v0.7): DATA ascii, binary and binary_compressed (LZF) are read;
// ascii and binary are written, with fields x y z intensity time ring [label].
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/point_fields.hpp"

namespace dynalabel::io {

struct PcdCloud {
  DecodedPoints points;
  std::size_t width = 0;
  std::size_t height = 0;
};

PcdCloud parsePcd(const std::uint8_t* data, std::size_t size, const std::string& name,
                  std::int64_t stamp_ns);

enum class PcdEncoding { Ascii, Binary };
std::vector<std::uint8_t> encodePcd(const Scan& scan, const Labels* labels, PcdEncoding encoding);

}  // namespace dynalabel::io
