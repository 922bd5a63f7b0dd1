#include "core/occupancy/range_choice.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace dynalabel::occupancy {
namespace {

constexpr double kHandHeldRange_m = 30.0;
constexpr double kVehicleRange_m = 50.0;
/// Faster than anyone walks or jogs with a sensor in hand.
constexpr double kVehicleSpeed_mps = 3.0;

double medianSpeed(const Sequence& sequence) {
  std::vector<double> speeds;
  const Trajectory& t = sequence.trajectory();
  for (std::size_t i = 1; i < sequence.size(); ++i) {
    const auto a = t.at(sequence.stamp(i - 1)), b = t.at(sequence.stamp(i));
    const double dt = static_cast<double>(sequence.stamp(i) - sequence.stamp(i - 1)) * 1e-9;
    if (a && b && dt > 0) speeds.push_back((b->translation() - a->translation()).norm() / dt);
  }
  if (speeds.empty()) return 0.0;
  std::nth_element(speeds.begin(), speeds.begin() + speeds.size() / 2, speeds.end());
  return speeds[speeds.size() / 2];
}

}  // namespace

RangeChoice chooseMaxRange(const Sequence& sequence) {
  const double speed = medianSpeed(sequence);
  char text[160];
  if (sequence.sensor().name == "hdl-64") {
    std::snprintf(text, sizeof(text), "%.0f m: a Velodyne HDL-64, mounted on a car as in KITTI",
                  kVehicleRange_m);
    return {kVehicleRange_m, text};
  }
  if (speed >= kVehicleSpeed_mps) {
    std::snprintf(text, sizeof(text), "%.0f m: the sensor moves at %.1f m/s, a vehicle",
                  kVehicleRange_m, speed);
    return {kVehicleRange_m, text};
  }
  std::snprintf(text, sizeof(text),
                "%.0f m: the paper's range for a hand-held sensor (it moves at %.1f m/s)",
                kHandHeldRange_m, speed);
  return {kHandHeldRange_m, text};
}

}  // namespace dynalabel::occupancy
