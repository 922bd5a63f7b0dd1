#pragma once
// A recorded sequence opened for reading. Scans are loaded on demand (a 2,000-scan sequence does
// not fit in memory); every implementation may be read from several threads at once.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/trajectory.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sensor_model.hpp"

namespace dynalabel {

struct SequenceInfo {
  std::string format;  ///< "semantic-kitti", "pcd", "doals-bag", "memory"
  std::string path;
  std::string sensor;  ///< sensor model name
  std::size_t scans = 0;
  bool has_poses = false;
  std::size_t labelled_scans = 0;
  std::string image_coordinates;   ///< where ring/column come from: "file", "scan order", ...
  std::vector<std::string> notes;  ///< anything the user should know about the data
};

class Sequence {
 public:
  virtual ~Sequence() = default;
  virtual const SequenceInfo& info() const = 0;
  virtual const SensorModel& sensor() const = 0;
  /// Sensor poses (world <- LiDAR); empty when the sequence has none.
  virtual const Trajectory& trajectory() const = 0;
  virtual std::int64_t stamp(std::size_t i) const = 0;
  /// Scan i as recorded (not deskewed), ring/column/time filled, pose from the trajectory.
  virtual Scan readScan(std::size_t i) const = 0;
  virtual bool hasLabels(std::size_t i) const = 0;
  virtual std::optional<Labels> readLabels(std::size_t i) const = 0;
  /// Checks every scan (and label) file without keeping it: one line per damaged file, naming
  /// it. The default reads each scan and its labels; formats with fixed record sizes check sizes.
  virtual std::vector<std::string> checkFiles() const;

  std::size_t size() const { return info().scans; }
};

/// A sequence held in memory (simulator output, tests, format conversions).
class InMemorySequence : public Sequence {
 public:
  InMemorySequence(SensorModel sensor, std::vector<Scan> scans, std::vector<Labels> labels = {});
  const SequenceInfo& info() const override { return info_; }
  const SensorModel& sensor() const override { return sensor_; }
  const Trajectory& trajectory() const override { return trajectory_; }
  std::int64_t stamp(std::size_t i) const override { return scans_.at(i).stamp_ns; }
  Scan readScan(std::size_t i) const override { return scans_.at(i); }
  bool hasLabels(std::size_t i) const override { return i < labels_.size() && !labels_[i].empty(); }
  std::optional<Labels> readLabels(std::size_t i) const override;
  /// Where the sequence is said to live (for registering it in a project).
  void setPath(std::string path) { info_.path = std::move(path); }

 private:
  SequenceInfo info_;
  SensorModel sensor_;
  std::vector<Scan> scans_;
  std::vector<Labels> labels_;
  Trajectory trajectory_;
};

/// The sensor pose at each scan's stamp, one per scan: the ground-truth path to compare an
/// estimate with (a sequence's trajectory may reach a sweep beyond either end). Empty when the
/// sequence has no poses.
Trajectory posesAtScans(const Sequence& sequence);

/// Opens a sequence in any supported format, chosen from what the path holds:
/// a SemanticKITTI sequence folder, a folder of PCD files, or a DOALS .bag file.
std::unique_ptr<Sequence> openSequence(const std::string& path);

}  // namespace dynalabel
