#pragma once
// Spinning LiDAR geometry: beam elevations, columns per sweep, sweep timing.
//
// Conventions shared by every sensor: column 0 looks backwards (azimuth +-pi) and columns
// advance in the order the sensor measures them (clockwise seen from above for Ouster,
// counter-clockwise for the Velodyne HDL-64 of KITTI); ring 0 is the top beam.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace dynalabel {

struct Scan;

struct SensorModel {
  std::string name;  ///< "os1-64", "hdl-64"
  int rings = 0;
  int columns = 0;
  double period_s = 0.1;              ///< one revolution
  double column0_time_s = 0.0;        ///< time of column 0 relative to the scan stamp
  std::vector<double> elevation_rad;  ///< per ring, top to bottom
  double min_range_m = 0.3;
  double max_range_m = 120.0;
  bool clockwise = true;  ///< rotation seen from above

  static const SensorModel& os1_64();
  static const SensorModel& hdl_64();
  /// "os1-64" or "hdl-64"; nullptr for any other name.
  static const SensorModel* byName(std::string_view name);
  /// Loads a custom sensor: name, rings, columns, period_s, column0_time_s and either
  /// elevation_deg (list, top first) or fov_up_deg/fov_down_deg (uniform spacing), clockwise.
  static SensorModel fromYaml(const std::string& path);

  double columnDuration() const { return period_s / columns; }
  double azimuthOfColumn(double column) const;    ///< radians, column centre at column + 0.5
  double columnCoordinate(double azimuth) const;  ///< continuous, in [0, columns)
  int columnOfAzimuth(double azimuth) const;
  double timeOfColumn(double column) const { return column0_time_s + column * columnDuration(); }
  /// Time of a point measured at `azimuth`, relative to the scan stamp.
  double timeOfAzimuth(double azimuth) const { return timeOfColumn(columnCoordinate(azimuth)); }
  /// Ring whose elevation is nearest to `elevation` (radians).
  int nearestRing(double elevation) const;
  /// The range-image pixel (ring * columns + column) a point in the sensor frame falls in, or
  /// -1 for the origin.
  int pixelOf(const Eigen::Vector3f& p) const;
  /// Unit direction of the centre of pixel (ring, column) in the sensor frame.
  Eigen::Vector3d beamDirection(int ring, double column) const;
};

/// Guesses the sensor of a scan from the spread of its elevation angles; nullopt if unsure.
std::optional<std::string> detectSensor(const Scan& scan);

}  // namespace dynalabel
