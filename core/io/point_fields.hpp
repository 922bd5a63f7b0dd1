#pragma once
// Decoding of point records described by named, typed fields, shared by the PCD reader and the
// ROS PointCloud2 reader: x/y/z, intensity, per-point time and ring under their usual names.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel {
struct SensorModel;
}

namespace dynalabel::io {

enum class ScalarType { I8, U8, I16, U16, I32, U32, F32, F64 };

std::size_t scalarSize(ScalarType type);
bool isFloat(ScalarType type);
double readScalar(const std::uint8_t* p, ScalarType type);

struct PointField {
  std::string name;
  std::size_t offset = 0;
  ScalarType type = ScalarType::F32;
  std::size_t count = 1;
};

struct PointLayout {
  std::vector<PointField> fields;
  std::size_t stride = 0;
  const PointField* find(std::initializer_list<const char*> names) const;
};

/// What decodePoints found besides x/y/z.
struct DecodedPoints {
  Scan scan;
  Labels labels;  ///< filled when the records have a "label" field
  bool has_ring = false;
  bool has_time = false;
  std::size_t non_finite = 0;  ///< points with NaN/inf coordinates, kept as "no return"
};

/// Decodes `count` records of `stride` bytes. Integer time fields are nanoseconds, float ones
/// seconds; absolute times (> 1e6 s) are made relative to `stamp_ns`. Throws Error when the
/// layout lacks x, y or z or a field lies outside the record.
DecodedPoints decodePoints(const std::uint8_t* data, std::size_t count, const PointLayout& layout,
                           std::int64_t stamp_ns, const std::string& name);

/// Completes ring, column and time from whatever the records carried: rings from the ring
/// field or the row of an organized cloud (`organized_rows` > 1), columns from per-point time
/// when known (exact for Ouster), else from the azimuth; missing times from the column.
void completeImageCoordinates(DecodedPoints& points, const SensorModel& sensor,
                              std::size_t organized_rows, std::size_t organized_cols);

}  // namespace dynalabel::io
