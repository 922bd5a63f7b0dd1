#pragma once
// DOALS recordings: a ROS 1 bag with sensor_msgs/PointCloud2 from the Ouster driver on
// /os1_cloud_node/points, sensor poses on /tf (map -> os1_lidar) and, beside the bag, the
// ground truth indices.csv (see doals_indices.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/scan/sequence.hpp"

namespace rosbag {
class Bag;
}

namespace dynalabel::io {

struct DoalsBagOptions {
  std::string cloud_topic = "/os1_cloud_node/points";
  std::string world_frame = "map";
  std::string lidar_frame;  ///< empty: the clouds' frame_id
  std::string indices_csv;  ///< empty: indices.csv or <bag stem>.indices.csv beside the bag
};

bool looksLikeBag(const std::filesystem::path& path);
std::unique_ptr<Sequence> openDoalsBag(const std::filesystem::path& path,
                                       const DoalsBagOptions& options = {});

/// Writes scans as the Ouster driver publishes them, each with a /tf pose.
class DoalsBagWriter {
 public:
  DoalsBagWriter(const std::filesystem::path& path, const SensorModel& sensor,
                 std::string world_frame = "map", std::string lidar_frame = "os1_lidar");
  ~DoalsBagWriter();
  DoalsBagWriter(const DoalsBagWriter&) = delete;
  DoalsBagWriter& operator=(const DoalsBagWriter&) = delete;

  /// Writes the cloud and the pose at its stamp. Returns, for every point of `scan`, its index
  /// in the written (organized) cloud — the index space of indices.csv.
  std::vector<std::uint32_t> writeScan(const Scan& scan);
  /// An extra /tf sample (poses at a higher rate than the scans).
  void writePose(std::int64_t stamp_ns, const Pose& world_from_lidar);
  void close();

 private:
  std::unique_ptr<rosbag::Bag> bag_;
  SensorModel sensor_;
  std::string world_frame_;
  std::string lidar_frame_;
};

}  // namespace dynalabel::io
