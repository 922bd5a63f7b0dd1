#include "core/io/rosbag/doals_bag.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/doals_indices.hpp"
#include "core/io/rosbag/pointcloud2.hpp"
#include "core/io/rosbag/transform_tree.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel::io {
struct CloudHeaderOnly {
  std_msgs::Header header;
};
}  // namespace dynalabel::io

// Reading only the header of a cloud message: matches any type and stops after the header.
namespace ros {
namespace message_traits {
template <>
struct MD5Sum<dynalabel::io::CloudHeaderOnly> {
  static const char* value() { return "*"; }
  static const char* value(const dynalabel::io::CloudHeaderOnly&) { return "*"; }
};
template <>
struct DataType<dynalabel::io::CloudHeaderOnly> {
  static const char* value() { return "*"; }
  static const char* value(const dynalabel::io::CloudHeaderOnly&) { return "*"; }
};
}  // namespace message_traits
namespace serialization {
template <>
struct Serializer<dynalabel::io::CloudHeaderOnly> {
  template <typename Stream>
  static void read(Stream& stream, dynalabel::io::CloudHeaderOnly& m) {
    stream.next(m.header);
  }
};
}  // namespace serialization
}  // namespace ros

namespace dynalabel::io {
namespace fs = std::filesystem;
namespace {

constexpr const char* kCloudType = "sensor_msgs/PointCloud2";

Pose poseOf(const geometry_msgs::Transform& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return p;
}

std::string stripSlash(std::string frame) {
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  return frame;
}

/// An Ouster-like sensor for clouds of `rings` x `columns`.
SensorModel sensorForCloud(std::size_t rings, std::size_t columns) {
  const SensorModel& os1 = SensorModel::os1_64();
  if (rings == 64 && (columns == 2048 || columns == 0)) return os1;
  SensorModel s = os1;
  s.name = "ouster-" + std::to_string(rings) + "x" + std::to_string(columns);
  s.rings = static_cast<int>(rings);
  s.columns = static_cast<int>(columns);
  s.elevation_rad.clear();
  for (std::size_t r = 0; r < rings; ++r)
    s.elevation_rad.push_back(
        (16.6 - static_cast<double>(r) * 33.2 / std::max<double>(1, rings - 1)) *
        3.14159265358979323846 / 180.0);
  return s;
}

class DoalsBagSequence final : public Sequence {
 public:
  DoalsBagSequence(const fs::path& path, const DoalsBagOptions& options) : path_(path) {
    info_.format = "doals-bag";
    info_.path = path.string();
    try {
      bag_.open(path.string(), rosbag::bagmode::Read);
      std::string topic = chooseCloudTopic(options.cloud_topic);
      view_ = std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery(topic));
      for (const rosbag::MessageInstance& m : *view_) {
        const auto header = m.instantiate<CloudHeaderOnly>();
        if (!header) failInFile(path.string(), "unreadable message on " + topic);
        messages_.push_back(m);
        stamps_.push_back(static_cast<std::int64_t>(header->header.stamp.toNSec()));
        if (frame_.empty()) frame_ = stripSlash(header->header.frame_id);
      }
      readTransforms(options);
    } catch (const rosbag::BagException& e) {
      failInFile(path.string(), std::string("cannot read bag: ") + e.what());
    }
    if (messages_.empty()) failInFile(path.string(), "no point clouds");
    for (std::size_t i = 1; i < stamps_.size(); ++i)
      if (stamps_[i] <= stamps_[i - 1])
        failInFile(path.string(), "cloud stamps do not increase at message " + std::to_string(i));
    info_.scans = messages_.size();
    const auto first = decodeMessage(0);
    sensor_ = sensorForCloud(first.second.height > 1 ? first.second.height : 64,
                             first.second.height > 1 ? first.second.width : 2048);
    info_.sensor = sensor_.name;
    try {
      trajectory_ = coverSweeps(
          trajectory_, stamps_, sensor_,
          [&](std::size_t i) { return "cloud " + std::to_string(i) + " (/tf of the LiDAR)"; },
          info_.notes);
    } catch (const Error& e) {
      failInFile(path_.string(), e.what());
    }
    info_.image_coordinates = first.first.has_ring ? "file" : "recovered";
    if (first.first.non_finite > 0)
      info_.notes.push_back("non-finite points are read as points without return");
    readGroundTruth(options);
  }

  const SequenceInfo& info() const override { return info_; }
  const SensorModel& sensor() const override { return sensor_; }
  const Trajectory& trajectory() const override { return trajectory_; }
  std::int64_t stamp(std::size_t i) const override { return stamps_.at(i); }
  bool hasLabels(std::size_t i) const override { return ground_truth_.count(stamps_.at(i)) > 0; }

  Scan readScan(std::size_t i) const override {
    auto [points, dims] = decodeMessage(i);
    completeImageCoordinates(points, sensor_, dims.height, dims.width);
    Scan scan = std::move(points.scan);
    scan.stamp_ns = stamps_[i];
    if (!trajectory_.empty()) {
      const auto pose = trajectory_.at(scan.stamp_ns);
      if (!pose) failInFile(path_.string(), "no pose for cloud " + std::to_string(i));
      scan.pose = *pose;
    }
    return scan;
  }

  std::optional<Labels> readLabels(std::size_t i) const override {
    const auto it = ground_truth_.find(stamps_.at(i));
    if (it == ground_truth_.end()) return std::nullopt;
    return labelsFromIndices(it->second, readScan(i),
                             indices_path_ + " (stamp " + std::to_string(it->first) + ")");
  }

 private:
  struct Dims {
    std::size_t height = 0, width = 0;
  };

  std::pair<DecodedPoints, Dims> decodeMessage(std::size_t i) const {
    sensor_msgs::PointCloud2::ConstPtr msg;
    {
      std::lock_guard<std::mutex> lock(mutex_);  // rosbag::Bag is not thread-safe
      try {
        msg = messages_.at(i).instantiate<sensor_msgs::PointCloud2>();
      } catch (const std::exception& e) {
        failInFile(path_.string(), "message " + std::to_string(i) + ": " + e.what());
      }
    }
    if (!msg) failInFile(path_.string(), "message " + std::to_string(i) + " is not a PointCloud2");
    const std::string where = path_.string() + " (cloud " + std::to_string(i) + ")";
    return {decodePointCloud2(*msg, where), Dims{msg->height, msg->width}};
  }

  std::string chooseCloudTopic(const std::string& wanted) {
    std::set<std::string> cloud_topics, all_topics;
    rosbag::View everything(bag_);
    for (const rosbag::ConnectionInfo* c : everything.getConnections()) {
      all_topics.insert(c->topic + " (" + c->datatype + ")");
      if (c->datatype == kCloudType) cloud_topics.insert(c->topic);
    }
    if (cloud_topics.count(wanted)) return wanted;
    std::string listing;
    for (const auto& t : all_topics) listing += (listing.empty() ? "" : ", ") + t;
    if (cloud_topics.size() == 1) {
      info_.notes.push_back("no clouds on " + wanted + "; using " + *cloud_topics.begin());
      return *cloud_topics.begin();
    }
    failInFile(path_.string(), "no sensor_msgs/PointCloud2 on topic " + wanted +
                                   "; topics in the bag: " + (listing.empty() ? "none" : listing));
  }

  void readTransforms(const DoalsBagOptions& options) {
    TransformTree tree;
    std::size_t samples = 0;
    rosbag::View tf_view(bag_, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static"}));
    for (const rosbag::MessageInstance& m : tf_view) {
      const auto msg = m.instantiate<tf2_msgs::TFMessage>();
      if (!msg) continue;
      const bool is_static = m.getTopic() == "/tf_static";
      for (const auto& t : msg->transforms) {
        tree.add(stripSlash(t.header.frame_id), stripSlash(t.child_frame_id),
                 static_cast<std::int64_t>(t.header.stamp.toNSec()), poseOf(t.transform),
                 is_static);
        ++samples;
      }
    }
    if (samples == 0) {
      info_.notes.push_back("no /tf in the bag: no poses");
      return;
    }
    const std::string lidar =
        options.lidar_frame.empty() ? (frame_.empty() ? "os1_lidar" : frame_) : options.lidar_frame;
    try {
      trajectory_ = tree.trajectory(options.world_frame, lidar);
    } catch (const Error& e) {
      failInFile(path_.string(), e.what());
    }
    info_.has_poses = true;
  }

  void readGroundTruth(const DoalsBagOptions& options) {
    std::vector<fs::path> candidates;
    if (!options.indices_csv.empty()) candidates.push_back(options.indices_csv);
    candidates.push_back(path_.parent_path() / (path_.stem().string() + ".indices.csv"));
    candidates.push_back(path_.parent_path() / "indices.csv");
    for (const auto& c : candidates) {
      if (!fs::exists(c)) {
        if (!options.indices_csv.empty() && c == candidates.front())
          failInFile(c.string(), "ground-truth file not found");
        continue;
      }
      indices_path_ = c.string();
      const DoalsIndices all = parseDoalsIndices(readTextFile(c), indices_path_);
      // Match each annotated stamp to the nearest cloud (within 1 ms).
      for (const auto& [stamp, list] : all) {
        const auto it = std::lower_bound(stamps_.begin(), stamps_.end(), stamp);
        std::int64_t best = -1;
        for (auto cand : {it, it == stamps_.begin() ? it : it - 1})
          if (cand != stamps_.end() && std::abs(*cand - stamp) <= 1'000'000) best = *cand;
        if (best < 0) {
          info_.notes.push_back("ground truth for stamp " + std::to_string(stamp) +
                                " has no cloud");
          continue;
        }
        ground_truth_[best] = list;
      }
      info_.labelled_scans = ground_truth_.size();
      return;
    }
  }

  fs::path path_;
  mutable std::mutex mutex_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  std::vector<rosbag::MessageInstance> messages_;
  std::vector<std::int64_t> stamps_;
  std::string frame_;
  Trajectory trajectory_;
  SensorModel sensor_;
  SequenceInfo info_;
  std::map<std::int64_t, std::vector<std::uint32_t>> ground_truth_;
  std::string indices_path_;
};

geometry_msgs::TransformStamped transformMsg(std::int64_t stamp_ns, const Pose& pose,
                                             const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header.stamp.fromNSec(static_cast<std::uint64_t>(stamp_ns));
  t.header.frame_id = parent;
  t.child_frame_id = child;
  const Eigen::Quaterniond q(pose.rotation());
  t.transform.rotation.w = q.w();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.translation.x = pose.translation().x();
  t.transform.translation.y = pose.translation().y();
  t.transform.translation.z = pose.translation().z();
  return t;
}

}  // namespace

bool looksLikeBag(const fs::path& path) {
  return fs::is_regular_file(path) && path.extension() == ".bag";
}

std::unique_ptr<Sequence> openDoalsBag(const fs::path& path, const DoalsBagOptions& options) {
  return std::make_unique<DoalsBagSequence>(path, options);
}

DoalsBagWriter::DoalsBagWriter(const fs::path& path, const SensorModel& sensor,
                               std::string world_frame, std::string lidar_frame)
    : bag_(std::make_unique<rosbag::Bag>()),
      sensor_(sensor),
      world_frame_(std::move(world_frame)),
      lidar_frame_(std::move(lidar_frame)) {
  try {
    bag_->open(path.string(), rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    failInFile(path.string(), std::string("cannot write bag: ") + e.what());
  }
}

DoalsBagWriter::~DoalsBagWriter() {
  try {
    close();
  } catch (...) {
  }
}

std::vector<std::uint32_t> DoalsBagWriter::writeScan(const Scan& scan) {
  const auto msg = encodeOusterCloud(scan, sensor_, lidar_frame_);
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(scan.stamp_ns));
  bag_->write("/os1_cloud_node/points", t, msg);
  writePose(scan.stamp_ns, scan.pose);
  std::vector<std::uint32_t> index(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i)
    index[i] =
        static_cast<std::uint32_t>(scan.ring[i]) * static_cast<std::uint32_t>(sensor_.columns) +
        scan.column[i];
  return index;
}

void DoalsBagWriter::writePose(std::int64_t stamp_ns, const Pose& world_from_lidar) {
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transformMsg(stamp_ns, world_from_lidar, world_frame_, lidar_frame_));
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(stamp_ns));
  bag_->write("/tf", t, tf);
}

void DoalsBagWriter::close() {
  if (bag_ && bag_->isOpen()) bag_->close();
}

}  // namespace dynalabel::io
