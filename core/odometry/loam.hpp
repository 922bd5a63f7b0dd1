#pragma once
// LOAM (Zhang & Singh, 2014) as the paper uses it: scan-to-scan odometry at every scan and
// scan-to-map refinement at every `mapping_period`-th scan (1 Hz at 10 Hz); the output pose is
// the odometry corrected by the latest mapping result, so it jumps where mapping corrects the
// drift. Given dynamic flags it is the paper's dynamic-object-aware LOAM.
#include <cstdint>
#include <vector>

#include "core/odometry/feature_map.hpp"
#include "core/odometry/loam_features.hpp"
#include "core/odometry/scan_to_map.hpp"
#include "core/odometry/scan_to_scan.hpp"

namespace dynalabel::odometry {

struct LoamConfig {
  FeatureConfig features;
  ScanToScanConfig scan_to_scan;
  ScanToMapConfig scan_to_map;
  int mapping_period = 10;
  /// Dynamic features kept (world frame) for display; beyond this they are only counted.
  std::size_t max_discarded_points = 3'000'000;
};

struct LoamStep {
  Pose pose = Pose::Identity();  ///< world <- sensor at the scan stamp (the output)
  bool mapped = false;           ///< scan-to-map ran on this scan
  double correction_m = 0.0;     ///< how far mapping moved the odometry's guess (the jump)
  std::size_t sharp = 0, flat = 0, less_sharp = 0, less_flat = 0;
  std::size_t discarded_edges = 0, discarded_planes = 0;
  std::size_t edge_matches = 0, plane_matches = 0;  ///< scan-to-scan
  bool degenerate = false;
};

class Loam {
 public:
  explicit Loam(const LoamConfig& config = {}, const Pose& origin = Pose::Identity());
  /// Processes the next scan (as recorded, not deskewed). `dynamic`: one flag per point
  /// (nullptr: standard LOAM).
  LoamStep process(const Scan& scan, const std::vector<std::uint8_t>* dynamic = nullptr);
  /// The same, for features extracted beforehand (extraction is independent per scan).
  LoamStep process(const Scan& scan, ScanFeatures features);

  const FeatureMap& map() const { return map_; }
  const std::vector<Eigen::Vector3f>& discardedPoints() const { return discarded_; }
  const LoamConfig& config() const { return config_; }

 private:
  void mapScan(const std::vector<Eigen::Vector3f>& edges,
               const std::vector<Eigen::Vector3f>& planes, LoamStep& step);
  /// The step from the first scan to the second, without a velocity to start from.
  ScanToScanResult matchFirstStep(const ScanFeatures& features, double period);
  void addToMap(const std::vector<Eigen::Vector3f>& edges,
                const std::vector<Eigen::Vector3f>& planes, const Pose& pose);

  LoamConfig config_;
  FeatureMap map_;
  ScanToScanTarget previous_;
  std::size_t scans_ = 0;
  std::int64_t previous_stamp_ = 0;
  double previous_period_s_ = 0.1;
  Pose last_motion_ = Pose::Identity();
  Pose odometry_ = Pose::Identity();  ///< chained scan-to-scan motion
  Pose correction_;                   ///< world <- odometry frame, from the latest mapping
  std::vector<Eigen::Vector3f> discarded_;
  FeatureCloud first_edges_, first_planes_;  ///< the first scan's, until its motion is known
};

}  // namespace dynalabel::odometry
