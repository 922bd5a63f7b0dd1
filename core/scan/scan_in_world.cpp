#include "core/scan/scan_in_world.hpp"

#include "core/common/error.hpp"
#include "core/scan/deskew.hpp"

namespace dynalabel {

ScanInWorld readScanInWorld(const Sequence& sequence, std::size_t index,
                            const Eigen::Vector3d& offset, bool deskew_it) {
  ScanInWorld w;
  w.scan = sequence.readScan(index);
  if (deskew_it) {
    try {
      deskew(w.scan, sequence.trajectory());
    } catch (const Error& e) {
      fail("scan " + std::to_string(index) + ": " + e.what());
    }
  }
  const SensorModel& sensor = sequence.sensor();
  w.image = RangeImage::fromScan(w.scan, sensor.rings, sensor.columns);
  Pose to_world = w.scan.pose;
  to_world.translation() -= offset;
  const Eigen::Matrix3f rotation = to_world.linear().cast<float>();
  const Eigen::Vector3f translation = to_world.translation().cast<float>();
  w.origin = translation;
  w.points.resize(w.scan.size());
  for (std::size_t i = 0; i < w.scan.size(); ++i)
    w.points[i] = rotation * w.scan.xyz[i] + translation;
  return w;
}

}  // namespace dynalabel
