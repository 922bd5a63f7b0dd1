#include "core/scan/image_coordinates.hpp"

#include <cmath>
#include <vector>

#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;

/// Rings from the scan order, or an empty vector when the order does not look ring by ring.
std::vector<std::uint16_t> ringsFromScanOrder(const Scan& scan, const SensorModel& sensor) {
  std::vector<std::uint16_t> ring(scan.size(), 0);
  int current = 0;
  double previous_yaw = 0.0;
  bool have_previous = false;
  std::vector<double> elevation_sum(static_cast<std::size_t>(sensor.rings), 0.0);
  std::vector<std::size_t> elevation_count(static_cast<std::size_t>(sensor.rings), 0);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.hasReturn(i)) {
      const auto& p = scan.xyz[i];
      const double yaw = std::atan2(p.y(), p.x());
      if (have_previous && previous_yaw < 0.0 && previous_yaw > -kHalfPi && yaw >= 0.0 &&
          yaw < kHalfPi) {
        ++current;
        if (current >= sensor.rings) return {};
      }
      previous_yaw = yaw;
      have_previous = true;
      elevation_sum[static_cast<std::size_t>(current)] += std::asin(p.z() / p.norm());
      ++elevation_count[static_cast<std::size_t>(current)];
    }
    ring[i] = static_cast<std::uint16_t>(current);
  }
  if (current != sensor.rings - 1) return {};
  // Rings must run from the top beam down.
  double last = 1e9;
  for (int r = 0; r < sensor.rings; ++r) {
    const auto n = elevation_count[static_cast<std::size_t>(r)];
    if (n == 0) continue;
    const double mean = elevation_sum[static_cast<std::size_t>(r)] / static_cast<double>(n);
    if (mean >= last) return {};
    last = mean;
  }
  return ring;
}

}  // namespace

void assignColumnsAndTimes(Scan& scan, const SensorModel& sensor) {
  const int cols = sensor.columns;
  std::vector<std::int32_t> owner(static_cast<std::size_t>(sensor.rings) * cols, -1);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i)) {
      scan.column[i] = 0;
      scan.time[i] = static_cast<float>(sensor.timeOfColumn(0.0));
      continue;
    }
    const auto& p = scan.xyz[i];
    const double azimuth = std::atan2(p.y(), p.x());
    const double u = sensor.columnCoordinate(azimuth);
    int col = std::min(cols - 1, static_cast<int>(u));
    const std::size_t row = scan.ring[i];
    if (row < static_cast<std::size_t>(sensor.rings)) {
      auto slot = [&](int c) -> std::int32_t& {
        return owner[row * cols + ((c % cols + cols) % cols)];
      };
      if (slot(col) >= 0) {
        const int side = (u - col) >= 0.5 ? 1 : -1;
        if (slot(col + side) < 0)
          col = ((col + side) % cols + cols) % cols;
        else if (slot(col - side) < 0)
          col = ((col - side) % cols + cols) % cols;
      }
      if (slot(col) < 0) slot(col) = static_cast<std::int32_t>(i);
    }
    scan.column[i] = static_cast<std::uint16_t>(col);
    scan.time[i] = static_cast<float>(sensor.timeOfColumn(u));
  }
}

RingSource assignImageCoordinates(Scan& scan, const SensorModel& sensor) {
  scan.ring.resize(scan.size());
  scan.column.resize(scan.size());
  scan.time.resize(scan.size());
  RingSource source = RingSource::ScanOrder;
  std::vector<std::uint16_t> rings = ringsFromScanOrder(scan, sensor);
  if (rings.empty()) {
    source = RingSource::Elevation;
    rings.resize(scan.size(), 0);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!scan.hasReturn(i)) continue;
      const auto& p = scan.xyz[i];
      rings[i] = static_cast<std::uint16_t>(sensor.nearestRing(std::asin(p.z() / p.norm())));
    }
  }
  scan.ring = std::move(rings);
  assignColumnsAndTimes(scan, sensor);
  return source;
}

std::string toString(RingSource source) {
  return source == RingSource::ScanOrder ? "scan order" : "elevation";
}

}  // namespace dynalabel
