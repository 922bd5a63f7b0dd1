#include "core/scan/sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

SensorModel makeOs1_64() {
  SensorModel s;
  s.name = "os1-64";
  s.rings = 64;
  s.columns = 2048;
  s.period_s = 0.1;
  s.column0_time_s = 0.0;  // Ouster stamps a sweep at its first column
  for (int r = 0; r < 64; ++r) s.elevation_rad.push_back((16.6 - r * 33.2 / 63.0) * kDeg);
  s.min_range_m = 0.3;
  s.max_range_m = 120.0;
  return s;
}

SensorModel makeHdl64() {
  SensorModel s;
  s.name = "hdl-64";
  s.rings = 64;
  s.columns = 2048;
  s.period_s = 0.1;
  // KITTI's poses and timestamps refer to the moment the sensor faces forward: mid-sweep.
  s.column0_time_s = -0.05;
  for (int r = 0; r < 32; ++r) s.elevation_rad.push_back((2.0 - r / 3.0) * kDeg);
  for (int r = 0; r < 32; ++r) s.elevation_rad.push_back((-8.83 - r * 0.5) * kDeg);
  s.min_range_m = 0.9;
  s.max_range_m = 120.0;
  // Measured on KITTI: deskewing with a counter-clockwise sweep closes the seam behind the car
  // (median range jump 0.76 m raw, 0.15 m deskewed), a clockwise one widens it (1.28 m).
  s.clockwise = false;
  return s;
}

}  // namespace

const SensorModel& SensorModel::os1_64() {
  static const SensorModel s = makeOs1_64();
  return s;
}

const SensorModel& SensorModel::hdl_64() {
  static const SensorModel s = makeHdl64();
  return s;
}

const SensorModel* SensorModel::byName(std::string_view name) {
  if (name == "os1-64") return &os1_64();
  if (name == "hdl-64") return &hdl_64();
  return nullptr;
}

SensorModel SensorModel::fromYaml(const std::string& path) {
  SensorModel s;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    s.name = n["name"].as<std::string>("custom");
    s.rings = n["rings"].as<int>();
    s.columns = n["columns"].as<int>();
    s.period_s = n["period_s"].as<double>(0.1);
    s.column0_time_s = n["column0_time_s"].as<double>(0.0);
    s.min_range_m = n["min_range_m"].as<double>(0.3);
    s.max_range_m = n["max_range_m"].as<double>(120.0);
    s.clockwise = n["clockwise"].as<bool>(true);
    if (n["elevation_deg"]) {
      for (double e : n["elevation_deg"].as<std::vector<double>>())
        s.elevation_rad.push_back(e * kDeg);
    } else {
      const double up = n["fov_up_deg"].as<double>();
      const double down = n["fov_down_deg"].as<double>();
      for (int r = 0; r < s.rings; ++r)
        s.elevation_rad.push_back((up - r * (up - down) / std::max(1, s.rings - 1)) * kDeg);
    }
  } catch (const YAML::Exception& e) {
    failInFile(path, std::string("invalid sensor description: ") + e.what());
  }
  if (s.rings <= 0 || s.rings > 1024 || s.columns <= 0 || s.columns > 65535)
    failInFile(path, "rings and columns must be positive (rings <= 1024, columns <= 65535)");
  if (static_cast<int>(s.elevation_rad.size()) != s.rings)
    failInFile(path, "elevation_deg needs one entry per ring");
  if (!(s.period_s > 0.0)) failInFile(path, "period_s must be positive");
  return s;
}

double SensorModel::azimuthOfColumn(double column) const {
  const double swept = 2.0 * kPi * (column + 0.5) / columns;
  return clockwise ? kPi - swept : swept - kPi;
}

double SensorModel::columnCoordinate(double azimuth) const {
  double u = (clockwise ? kPi - azimuth : azimuth + kPi) / (2.0 * kPi);
  u -= std::floor(u);
  const double c = u * columns;
  // Just below 1, u * columns can round up to columns; nextafter only then (it is a call).
  return c < columns ? c : std::nextafter(static_cast<double>(columns), 0.0);
}

int SensorModel::columnOfAzimuth(double azimuth) const {
  return std::min(columns - 1, static_cast<int>(columnCoordinate(azimuth)));
}

int SensorModel::nearestRing(double elevation) const {
  // Elevations decrease with the ring index. `hi` is the first ring at or below `elevation`
  // (what a binary search finds), walked to from where evenly spaced rings would put it: a step
  // or two for real sensors, whose spacing is nearly even, instead of a search on every point.
  const int n = static_cast<int>(elevation_rad.size());
  if (n == 0 || std::isnan(elevation)) return 0;
  const double top = elevation_rad.front(), bottom = elevation_rad.back();
  int hi = 0;
  if (n > 1 && top > bottom) {
    const double guess = std::ceil((top - elevation) / (top - bottom) * (n - 1));
    hi = static_cast<int>(std::clamp(guess, 0.0, static_cast<double>(n)));
  }
  while (hi > 0 && elevation_rad[static_cast<std::size_t>(hi - 1)] <= elevation) --hi;
  while (hi < n && elevation_rad[static_cast<std::size_t>(hi)] > elevation) ++hi;
  if (hi == 0) return 0;
  if (hi == n) return rings - 1;
  return (elevation_rad[static_cast<std::size_t>(hi - 1)] - elevation <
          elevation - elevation_rad[static_cast<std::size_t>(hi)])
             ? hi - 1
             : hi;
}

int SensorModel::pixelOf(const Eigen::Vector3f& p) const {
  const float r = p.norm();
  if (!(r > 0.0f)) return -1;
  const int ring = nearestRing(std::asin(std::clamp(p.z() / r, -1.0f, 1.0f)));
  return ring * columns + columnOfAzimuth(std::atan2(p.y(), p.x()));
}

Eigen::Vector3d SensorModel::beamDirection(int ring, double column) const {
  const double az = azimuthOfColumn(column);
  const double el = elevation_rad[static_cast<std::size_t>(ring)];
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

std::optional<std::string> detectSensor(const Scan& scan) {
  std::vector<float> elevations;
  elevations.reserve(scan.size() / 16 + 1);
  for (std::size_t i = 0; i < scan.size(); i += 16) {
    const float r = scan.range(i);
    if (r > 0.5f) elevations.push_back(std::asin(scan.xyz[i].z() / r));
  }
  if (elevations.size() < 100) return std::nullopt;
  std::sort(elevations.begin(), elevations.end());
  const double lo = elevations[elevations.size() / 200] / kDeg;
  const double hi = elevations[elevations.size() - 1 - elevations.size() / 200] / kDeg;
  if (lo < -19.0 && hi < 5.0) return "hdl-64";
  if (lo > -18.0 && hi > 8.0 && hi < 18.0) return "os1-64";
  return std::nullopt;
}

}  // namespace dynalabel
