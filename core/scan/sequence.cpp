#include "core/scan/sequence.hpp"

#include "core/common/error.hpp"

namespace dynalabel {

InMemorySequence::InMemorySequence(SensorModel sensor, std::vector<Scan> scans,
                                   std::vector<Labels> labels)
    : sensor_(std::move(sensor)), scans_(std::move(scans)), labels_(std::move(labels)) {
  std::vector<StampedPose> poses;
  for (const Scan& s : scans_) poses.push_back({s.stamp_ns, s.pose});
  trajectory_ = Trajectory(std::move(poses));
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

std::optional<Labels> InMemorySequence::readLabels(std::size_t i) const {
  if (!hasLabels(i)) return std::nullopt;
  return labels_[i];
}

}  // namespace dynalabel
