#include "core/scan/sequence.hpp"

#include "core/common/error.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel {

InMemorySequence::InMemorySequence(SensorModel sensor, std::vector<Scan> scans,
                                   std::vector<Labels> labels)
    : sensor_(std::move(sensor)), scans_(std::move(scans)), labels_(std::move(labels)) {
  std::vector<StampedPose> poses;
  std::vector<std::int64_t> stamps;
  for (const Scan& s : scans_) {
    poses.push_back({s.stamp_ns, s.pose});
    stamps.push_back(s.stamp_ns);
  }
  trajectory_ = coverSweeps(
      Trajectory(std::move(poses)), stamps, sensor_,
      [](std::size_t i) { return std::to_string(i); }, info_.notes);
  info_.format = "memory";
  info_.sensor = sensor_.name;
  info_.scans = scans_.size();
  info_.has_poses = true;
  info_.image_coordinates = "file";
  for (std::size_t i = 0; i < scans_.size(); ++i) {
    if (i < labels_.size() && !labels_[i].empty()) {
      if (labels_[i].size() != scans_[i].size())
        fail("labels of scan " + std::to_string(i) + " do not match its point count");
      ++info_.labelled_scans;
    }
  }
}

Trajectory posesAtScans(const Sequence& sequence) {
  if (sequence.trajectory().empty()) return {};
  std::vector<StampedPose> poses;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const auto pose = sequence.trajectory().at(sequence.stamp(i));
    if (!pose) fail("no pose for scan " + std::to_string(i));
    poses.push_back({sequence.stamp(i), *pose});
  }
  return Trajectory(std::move(poses));
}

std::vector<std::string> Sequence::checkFiles() const {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < size(); ++i) {
    try {
      const Scan scan = readScan(i);
      if (const auto labels = readLabels(i); labels && labels->size() != scan.size())
        problems.push_back("scan " + std::to_string(i) + ": " + std::to_string(labels->size()) +
                           " labels for " + std::to_string(scan.size()) + " points");
    } catch (const Error& e) {
      problems.push_back(e.what());
    }
  }
  return problems;
}

std::optional<Labels> InMemorySequence::readLabels(std::size_t i) const {
  if (!hasLabels(i)) return std::nullopt;
  return labels_[i];
}

}  // namespace dynalabel
