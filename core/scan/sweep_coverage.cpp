#include "core/scan/sweep_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel {
namespace {

std::int64_t nanoseconds(double seconds) {
  return std::llround(seconds * 1e9);
}

std::string seconds(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f s", static_cast<double>(ns) * 1e-9);
  return text;
}

}  // namespace

std::pair<std::int64_t, std::int64_t> sweepSpan(std::int64_t stamp_ns, const SensorModel& sensor) {
  const std::int64_t start = stamp_ns + nanoseconds(sensor.column0_time_s);
  return {start, start + nanoseconds(sensor.period_s)};
}

Trajectory coverSweeps(const Trajectory& trajectory, const std::vector<std::int64_t>& stamps,
                       const SensorModel& sensor,
                       const std::function<std::string(std::size_t)>& scan_name,
                       std::vector<std::string>& notes) {
  if (trajectory.empty() || stamps.empty()) return trajectory;
  std::int64_t first = sweepSpan(stamps.front(), sensor).first;
  std::int64_t last = sweepSpan(stamps.front(), sensor).second;
  for (const std::int64_t s : stamps) {
    first = std::min(first, sweepSpan(s, sensor).first);
    last = std::max(last, sweepSpan(s, sensor).second);
  }
  const std::int64_t reach = nanoseconds(sensor.period_s);
  const std::int64_t before = std::clamp<std::int64_t>(trajectory.firstStamp() - first, 0, reach);
  const std::int64_t after = std::clamp<std::int64_t>(last - trajectory.lastStamp(), 0, reach);
  Trajectory covered =
      trajectory.extendedTo(trajectory.firstStamp() - before, trajectory.lastStamp() + after);
  if (before > 0 || after > 0) {
    std::string note = "trajectory extended at constant velocity to cover the sweeps:";
    if (before > 0) note += " " + seconds(before) + " before the first pose";
    if (before > 0 && after > 0) note += " and";
    if (after > 0) note += " " + seconds(after) + " after the last pose";
    notes.push_back(note);
  }
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const auto [from, to] = sweepSpan(stamps[i], sensor);
    if (covered.at(from) && covered.at(to)) continue;
    fail("scan " + scan_name(i) + ": no pose for its sweep " + seconds(from) + " to " +
         seconds(to) + "; the poses cover " + seconds(trajectory.firstStamp()) + " to " +
         seconds(trajectory.lastStamp()) + " (extended by at most one sweep, " + seconds(reach) +
         ", at either end)");
  }
  return covered;
}

Trajectory coverSweeps(const Trajectory& trajectory, const Sequence& sequence) {
  std::vector<std::int64_t> stamps(sequence.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) stamps[i] = sequence.stamp(i);
  std::vector<std::string> notes;
  return coverSweeps(
      trajectory, stamps, sequence.sensor(), [](std::size_t i) { return std::to_string(i); },
      notes);
}

}  // namespace dynalabel
