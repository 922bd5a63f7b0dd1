#pragma once
// The labeller's maximum range when the user leaves it to the data. The paper labels a
// hand-held OS1-64 indoors up to 30 m; a car-mounted 64-beam sensor sees moving cars at 30-50 m
// as a matter of course (SemanticKITTI scores every range).
#include <string>

#include "core/scan/sequence.hpp"

namespace dynalabel::occupancy {

struct RangeChoice {
  double max_range_m = 30.0;
  std::string reason;  ///< one line for the report
};

/// 50 m for a Velodyne HDL-64 (the car-mounted KITTI sensor) or a platform moving at vehicle
/// speed (median >= 3 m/s between scans); the paper's 30 m otherwise.
RangeChoice chooseMaxRange(const Sequence& sequence);

}  // namespace dynalabel::occupancy
