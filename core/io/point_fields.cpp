#include "core/io/point_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/common/error.hpp"
#include "core/scan/image_coordinates.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel::io {
namespace {

template <typename T>
double load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

}  // namespace

std::size_t scalarSize(ScalarType type) {
  switch (type) {
    case ScalarType::I8:
    case ScalarType::U8:
      return 1;
    case ScalarType::I16:
    case ScalarType::U16:
      return 2;
    case ScalarType::I32:
    case ScalarType::U32:
    case ScalarType::F32:
      return 4;
    case ScalarType::F64:
      return 8;
  }
  return 1;
}

bool isFloat(ScalarType type) {
  return type == ScalarType::F32 || type == ScalarType::F64;
}

double readScalar(const std::uint8_t* p, ScalarType type) {
  switch (type) {
    case ScalarType::I8:
      return load<std::int8_t>(p);
    case ScalarType::U8:
      return load<std::uint8_t>(p);
    case ScalarType::I16:
      return load<std::int16_t>(p);
    case ScalarType::U16:
      return load<std::uint16_t>(p);
    case ScalarType::I32:
      return load<std::int32_t>(p);
    case ScalarType::U32:
      return load<std::uint32_t>(p);
    case ScalarType::F32:
      return load<float>(p);
    case ScalarType::F64:
      return load<double>(p);
  }
  return 0.0;
}

const PointField* PointLayout::find(std::initializer_list<const char*> names) const {
  for (const char* n : names)
    for (const auto& f : fields)
      if (f.name == n) return &f;
  return nullptr;
}

DecodedPoints decodePoints(const std::uint8_t* data, std::size_t count, const PointLayout& layout,
                           std::int64_t stamp_ns, const std::string& name) {
  for (const auto& f : layout.fields)
    if (f.offset + scalarSize(f.type) * f.count > layout.stride)
      failInFile(name, "field '" + f.name + "' lies outside the " + std::to_string(layout.stride) +
                           "-byte point record");
  const PointField* fx = layout.find({"x"});
  const PointField* fy = layout.find({"y"});
  const PointField* fz = layout.find({"z"});
  if (!fx || !fy || !fz) failInFile(name, "points need x, y and z fields");
  const PointField* fi = layout.find({"intensity", "i", "signal", "reflectivity"});
  const PointField* ft = layout.find({"t", "time", "timestamp", "offset_time"});
  const PointField* fr = layout.find({"ring", "channel", "row"});
  const PointField* fl = layout.find({"label"});

  DecodedPoints out;
  out.scan.resize(count);
  out.has_ring = fr != nullptr;
  out.has_time = ft != nullptr;
  if (fl) out.labels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* rec = data + i * layout.stride;
    const double x = readScalar(rec + fx->offset, fx->type);
    const double y = readScalar(rec + fy->offset, fy->type);
    const double z = readScalar(rec + fz->offset, fz->type);
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) {
      out.scan.xyz[i] = Eigen::Vector3d(x, y, z).cast<float>();
    } else {
      ++out.non_finite;  // keeps its slot as a point without return
    }
    if (fi) {
      const double v = readScalar(rec + fi->offset, fi->type);
      out.scan.intensity[i] = std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
    if (ft) {
      double t = readScalar(rec + ft->offset, ft->type);
      if (!isFloat(ft->type))
        t *= 1e-9;
      else if (std::abs(t) > 1e6)
        t -= static_cast<double>(stamp_ns) * 1e-9;
      out.scan.time[i] = std::isfinite(t) ? static_cast<float>(t) : 0.0f;
    }
    if (fr) {
      const double r = readScalar(rec + fr->offset, fr->type);
      out.scan.ring[i] = (r >= 0 && r < 65536) ? static_cast<std::uint16_t>(r) : 0;
    }
    if (fl) out.labels[i] = static_cast<Label>(readScalar(rec + fl->offset, fl->type));
  }
  return out;
}

void completeImageCoordinates(DecodedPoints& points, const SensorModel& sensor,
                              std::size_t organized_rows, std::size_t organized_cols) {
  Scan& scan = points.scan;
  const bool organized = organized_rows > 1 && organized_rows * organized_cols == scan.size();
  if (!points.has_ring && !organized) {
    assignImageCoordinates(scan, sensor);  // rings, columns and times from the geometry
    return;
  }
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!points.has_ring) scan.ring[i] = static_cast<std::uint16_t>(i / organized_cols);
    if (scan.ring[i] >= sensor.rings) scan.ring[i] = static_cast<std::uint16_t>(sensor.rings - 1);
  }
  if (points.has_time) {
    const double dt = sensor.columnDuration();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const long c = std::lround((scan.time[i] - sensor.column0_time_s) / dt);
      scan.column[i] = static_cast<std::uint16_t>(std::clamp<long>(c, 0, sensor.columns - 1));
    }
    return;
  }
  if (organized && organized_cols == static_cast<std::size_t>(sensor.columns)) {
    for (std::size_t i = 0; i < scan.size(); ++i) {
      scan.column[i] = static_cast<std::uint16_t>(i % organized_cols);
      scan.time[i] = static_cast<float>(sensor.timeOfColumn(scan.column[i]));
    }
    return;
  }
  assignColumnsAndTimes(scan, sensor);
}

}  // namespace dynalabel::io
