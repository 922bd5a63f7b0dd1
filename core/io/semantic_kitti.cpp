#include "core/io/semantic_kitti.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/kitti_files.hpp"
#include "core/scan/image_coordinates.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel::io {
namespace fs = std::filesystem;
namespace {

fs::path resolveSequenceFolder(const fs::path& path) {
  if (fs::is_directory(path / "velodyne")) return path;
  const fs::path root = fs::is_directory(path / "sequences") ? path / "sequences" : path;
  std::vector<fs::path> candidates;
  if (fs::is_directory(root)) {
    for (const auto& e : fs::directory_iterator(root))
      if (e.is_directory() && fs::is_directory(e.path() / "velodyne"))
        candidates.push_back(e.path());
  }
  if (candidates.size() == 1) return candidates.front();
  if (candidates.empty())
    failInFile(path.string(), "no velodyne/ folder: not a SemanticKITTI sequence");
  std::sort(candidates.begin(), candidates.end());
  std::string names;
  for (const auto& c : candidates) names += " " + c.filename().string();
  failInFile(path.string(), "holds several sequences; choose one of:" + names);
}

class SemanticKittiSequence final : public Sequence {
 public:
  explicit SemanticKittiSequence(const fs::path& path) : dir_(resolveSequenceFolder(path)) {
    for (const auto& e : fs::directory_iterator(dir_ / "velodyne"))
      if (e.is_regular_file() && e.path().extension() == ".bin")
        stems_.push_back(e.path().stem().string());
    std::sort(stems_.begin(), stems_.end());
    if (stems_.empty()) failInFile((dir_ / "velodyne").string(), "no .bin scans");
    info_.format = "semantic-kitti";
    info_.path = dir_.string();
    info_.scans = stems_.size();
    for (const auto& stem : stems_) {
      const bool has = fs::exists(labelPath(stem));
      has_labels_.push_back(has);
      info_.labelled_scans += has ? 1 : 0;
    }
    readStampsAndPoses();
    chooseSensor();
    trajectory_ = coverSweeps(
        trajectory_, stamps_, sensor_,
        [&](std::size_t i) { return (fs::path("velodyne") / (stems_[i] + ".bin")).string(); },
        info_.notes);
    has_point_info_ = fs::is_directory(dir_ / "point_info");
    if (has_point_info_) {
      info_.image_coordinates = "file";
    } else {
      Scan first = readRaw(0);
      info_.image_coordinates = toString(assignImageCoordinates(first, sensor_));
    }
  }

  const SequenceInfo& info() const override { return info_; }
  const SensorModel& sensor() const override { return sensor_; }
  const Trajectory& trajectory() const override { return trajectory_; }
  std::int64_t stamp(std::size_t i) const override { return stamps_.at(i); }
  bool hasLabels(std::size_t i) const override { return has_labels_.at(i); }

  Scan readScan(std::size_t i) const override {
    Scan scan = readRaw(i);
    if (has_point_info_) {
      const fs::path p = dir_ / "point_info" / (stems_[i] + ".bin");
      const auto bytes = readBinaryFile(p);
      parsePointInfo(bytes.data(), bytes.size(), p.string(), scan);
    } else {
      assignImageCoordinates(scan, sensor_);
    }
    scan.stamp_ns = stamps_[i];
    if (!trajectory_.empty()) scan.pose = *trajectory_.at(scan.stamp_ns);
    return scan;
  }

  std::vector<std::string> checkFiles() const override {
    std::vector<std::string> problems;
    for (const auto& stem : stems_) {
      const fs::path bin = dir_ / "velodyne" / (stem + ".bin");
      const auto bytes = fs::file_size(bin);
      if (bytes % 16 != 0) {
        problems.push_back(bin.string() + ": truncated: " + std::to_string(bytes) +
                           " bytes is not a whole number of 16-byte points");
        continue;
      }
      const auto points = bytes / 16;
      auto expect = [&](const fs::path& file, std::uintmax_t record, const char* what) {
        if (!fs::exists(file)) return;
        const auto size = fs::file_size(file);
        if (size != points * record)
          problems.push_back(file.string() + ": " + std::to_string(size) + " bytes, expected " +
                             std::to_string(points * record) + " (" + std::to_string(points) +
                             " points x " + std::to_string(record) + "-byte " + what + ")");
      };
      expect(labelPath(stem), 4, "labels");
      if (has_point_info_) {
        const fs::path info = dir_ / "point_info" / (stem + ".bin");
        if (!fs::exists(info))
          problems.push_back(info.string() + ": missing (point_info/ holds the other scans)");
        expect(info, 8, "ring/column/time records");
      }
    }
    return problems;
  }

  std::optional<Labels> readLabels(std::size_t i) const override {
    if (!has_labels_.at(i)) return std::nullopt;
    const fs::path p = labelPath(stems_[i]);
    const auto bytes = readBinaryFile(p);
    const auto points = fs::file_size(dir_ / "velodyne" / (stems_[i] + ".bin")) / 16;
    return parseLabelFile(bytes.data(), bytes.size(), p.string(), points);
  }

 private:
  fs::path labelPath(const std::string& stem) const { return dir_ / "labels" / (stem + ".label"); }

  Scan readRaw(std::size_t i) const {
    const fs::path p = dir_ / "velodyne" / (stems_[i] + ".bin");
    const auto bytes = readBinaryFile(p);
    return parseVelodyneBin(bytes.data(), bytes.size(), p.string());
  }

  void readStampsAndPoses() {
    const fs::path times_path = dir_ / "times.txt";
    std::vector<double> times;
    if (fs::exists(times_path)) {
      times = parseTimes(readTextFile(times_path), times_path.string());
      if (times.size() < stems_.size())
        failInFile(times_path.string(), std::to_string(times.size()) + " times for " +
                                            std::to_string(stems_.size()) + " scans");
    } else {
      for (std::size_t i = 0; i < stems_.size(); ++i) times.push_back(0.1 * static_cast<double>(i));
      info_.notes.push_back("no times.txt: scans assumed 0.1 s apart");
    }
    for (std::size_t i = 0; i < stems_.size(); ++i)
      stamps_.push_back(static_cast<std::int64_t>(std::llround(times[i] * 1e9)));

    const fs::path poses_path = dir_ / "poses.txt";
    if (!fs::exists(poses_path)) {
      info_.notes.push_back("no poses.txt: the labeler and odometry evaluation need poses");
      return;
    }
    const auto poses = parseKittiPoses(readTextFile(poses_path), poses_path.string());
    if (poses.size() < stems_.size())
      failInFile(poses_path.string(), "fewer poses than scans: " + std::to_string(poses.size()) +
                                          " poses for " + std::to_string(stems_.size()) + " scans");
    Pose tr = Pose::Identity();
    const fs::path calib_path = dir_ / "calib.txt";
    if (fs::exists(calib_path)) {
      if (auto parsed = parseKittiCalibTr(readTextFile(calib_path), calib_path.string()))
        tr = *parsed;
      else
        info_.notes.push_back("calib.txt has no Tr line: poses taken as LiDAR poses");
    }
    // poses.txt holds camera-0 poses; the LiDAR pose is inv(Tr) * P * Tr.
    const Pose tr_inv = tr.inverse();
    const std::size_t n = std::min(poses.size(), times.size());
    std::vector<StampedPose> stamped;
    for (std::size_t i = 0; i < n; ++i)
      stamped.push_back(
          {static_cast<std::int64_t>(std::llround(times[i] * 1e9)), tr_inv * poses[i] * tr});
    trajectory_ = Trajectory(std::move(stamped));
    info_.has_poses = true;
  }

  void chooseSensor() {
    const fs::path meta = dir_ / "dynalabel.json";
    std::string name;
    if (fs::exists(meta)) {
      try {
        name = nlohmann::json::parse(readTextFile(meta)).value("sensor", "");
      } catch (const nlohmann::json::exception& e) {
        failInFile(meta.string(), std::string("invalid JSON: ") + e.what());
      }
    }
    if (name.empty()) {
      const auto detected = detectSensor(readRaw(0));
      name = detected.value_or("hdl-64");
      if (!detected)
        info_.notes.push_back("sensor not recognised from elevations; assuming hdl-64");
    }
    const SensorModel* model = SensorModel::byName(name);
    if (!model) failInFile(meta.string(), "unknown sensor '" + name + "'");
    sensor_ = *model;
    info_.sensor = sensor_.name;
  }

  fs::path dir_;
  std::vector<std::string> stems_;
  std::vector<bool> has_labels_;
  std::vector<std::int64_t> stamps_;
  Trajectory trajectory_;
  SensorModel sensor_;
  SequenceInfo info_;
  bool has_point_info_ = false;
};

}  // namespace

bool looksLikeSemanticKitti(const fs::path& path) {
  if (fs::is_directory(path / "velodyne")) return true;
  const fs::path root = fs::is_directory(path / "sequences") ? path / "sequences" : path;
  if (!fs::is_directory(root)) return false;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory() && fs::is_directory(e.path() / "velodyne")) return true;
  return false;
}

std::unique_ptr<Sequence> openSemanticKitti(const fs::path& path) {
  return std::make_unique<SemanticKittiSequence>(path);
}

SemanticKittiWriter::SemanticKittiWriter(fs::path dir, std::string sensor, Options options)
    : dir_(std::move(dir)), sensor_(std::move(sensor)), options_(options) {
  fs::create_directories(dir_ / "labels");
  if (options_.write_velodyne) fs::create_directories(dir_ / "velodyne");
  if (options_.write_point_info) fs::create_directories(dir_ / "point_info");
}

std::string SemanticKittiWriter::scanName(std::size_t index) {
  char name[16];
  std::snprintf(name, sizeof(name), "%06zu", index);
  return name;
}

void SemanticKittiWriter::writeScan(std::size_t index, const Scan& scan, const Labels* labels) {
  const std::string name = scanName(index);
  if (options_.write_velodyne) {
    const auto bin = encodeVelodyneBin(scan);
    writeFileAtomically(dir_ / "velodyne" / (name + ".bin"), bin.data(), bin.size());
  }
  if (options_.write_point_info) {
    const auto info = encodePointInfo(scan);
    writeFileAtomically(dir_ / "point_info" / (name + ".bin"), info.data(), info.size());
  }
  if (labels) {
    if (labels->size() != scan.size())
      fail("scan " + name + ": " + std::to_string(labels->size()) + " labels for " +
           std::to_string(scan.size()) + " points");
    writeFileAtomically(dir_ / "labels" / (name + ".label"), labels->data(), labels->size() * 4);
  }
  const std::lock_guard<std::mutex> lock(poses_mutex_);
  poses_.push_back({index, {scan.stamp_ns, scan.pose}});
}

void SemanticKittiWriter::finish() {
  const std::lock_guard<std::mutex> lock(poses_mutex_);
  std::sort(poses_.begin(), poses_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Pose> poses;
  std::ostringstream times;
  times << std::fixed << std::setprecision(9);
  for (const auto& [index, sp] : poses_) {
    poses.push_back(sp.pose);
    times << static_cast<double>(sp.stamp_ns) * 1e-9 << '\n';
  }
  writeFileAtomically(dir_ / "poses.txt", formatKittiPoses(poses));
  writeFileAtomically(dir_ / "times.txt", times.str());
  writeFileAtomically(dir_ / "calib.txt", formatKittiCalib(Pose::Identity()));
  nlohmann::json meta = {{"sensor", sensor_}, {"writer", "dynalabel"}};
  writeFileAtomically(dir_ / "dynalabel.json", meta.dump(2) + "\n");
}

}  // namespace dynalabel::io
