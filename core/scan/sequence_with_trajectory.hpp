#pragma once
// A sequence seen with other sensor poses (refined or estimated ones): scans, labels and stamps
// come from the wrapped sequence, poses from the given trajectory.
#include "core/scan/sequence.hpp"

namespace dynalabel {

class SequenceWithTrajectory final : public Sequence {
 public:
  SequenceWithTrajectory(const Sequence& base, Trajectory trajectory);
  const SequenceInfo& info() const override { return info_; }
  const SensorModel& sensor() const override { return base_.sensor(); }
  const Trajectory& trajectory() const override { return trajectory_; }
  std::int64_t stamp(std::size_t i) const override { return base_.stamp(i); }
  Scan readScan(std::size_t i) const override;
  bool hasLabels(std::size_t i) const override { return base_.hasLabels(i); }
  std::optional<Labels> readLabels(std::size_t i) const override { return base_.readLabels(i); }

 private:
  const Sequence& base_;
  Trajectory trajectory_;
  SequenceInfo info_;
};

}  // namespace dynalabel
