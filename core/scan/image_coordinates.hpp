#pragma once
// Recovers ring, column and per-point time for scans whose files carry none (KITTI .bin).
#include <string>

namespace dynalabel {

struct Scan;
struct SensorModel;

enum class RingSource { ScanOrder, Elevation };

/// KITTI stores a sweep ring by ring, each ring starting where the azimuth crosses 0 (facing
/// forward). When the scan order shows exactly `sensor.rings` such rings with elevations falling
/// ring after ring, rings come from the order; otherwise each point takes the ring with the
/// nearest elevation. Columns come from the azimuth; a point whose pixel is taken moves to the
/// free neighbouring column on its side, as firing jitter puts neighbours within one column.
/// Times come from the azimuth, in the sensor's sweep timing. Returns how rings were found.
RingSource assignImageCoordinates(Scan& scan, const SensorModel& sensor);

/// Column and time from the azimuth only (rings already known).
void assignColumnsAndTimes(Scan& scan, const SensorModel& sensor);

std::string toString(RingSource source);

}  // namespace dynalabel
