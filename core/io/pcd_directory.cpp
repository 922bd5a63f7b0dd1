#include "core/io/pcd_directory.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/text_parse.hpp"
#include "core/io/kitti_files.hpp"
#include "core/io/pcd.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/scan/sweep_coverage.hpp"

namespace dynalabel::io {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> listPcdFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".pcd") files.push_back(e.path());
  // Numeric names sort by value (stamps of different lengths), others by name.
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    const auto va = parseDouble(a.stem().string());
    const auto vb = parseDouble(b.stem().string());
    if (va && vb && *va != *vb) return *va < *vb;
    return a.filename() < b.filename();
  });
  return files;
}

/// A stamp read from a file name: integers above 1e12 are nanoseconds, decimals are seconds.
std::optional<std::int64_t> stampFromName(const std::string& stem) {
  if (stem.find('.') != std::string::npos) {
    if (auto s = parseDouble(stem)) return static_cast<std::int64_t>(std::llround(*s * 1e9));
    return std::nullopt;
  }
  if (auto n = parseInt64(stem); n && *n > 1'000'000'000'000LL) return *n;
  return std::nullopt;
}

class PcdDirectorySequence final : public Sequence {
 public:
  explicit PcdDirectorySequence(const fs::path& dir) : dir_(dir), files_(listPcdFiles(dir)) {
    if (files_.empty()) failInFile(dir.string(), "no .pcd files");
    info_.format = "pcd";
    info_.path = dir.string();
    info_.scans = files_.size();
    readStamps();
    readPoses();
    const PcdCloud first = load(0);
    chooseSensor(first.points.scan);
    trajectory_ = coverSweeps(
        trajectory_, stamps_, sensor_, [&](std::size_t i) { return files_[i].filename().string(); },
        info_.notes);
    labelled_ = !first.points.labels.empty();
    info_.labelled_scans = labelled_ ? files_.size() : 0;
    info_.image_coordinates = first.points.has_ring ? "file" : "recovered";
  }

  const SequenceInfo& info() const override { return info_; }
  const SensorModel& sensor() const override { return sensor_; }
  const Trajectory& trajectory() const override { return trajectory_; }
  std::int64_t stamp(std::size_t i) const override { return stamps_.at(i); }
  bool hasLabels(std::size_t) const override { return labelled_; }

  Scan readScan(std::size_t i) const override {
    PcdCloud cloud = load(i);
    completeImageCoordinates(cloud.points, sensor_, cloud.height, cloud.width);
    Scan scan = std::move(cloud.points.scan);
    scan.stamp_ns = stamps_[i];
    if (!trajectory_.empty()) scan.pose = *trajectory_.at(scan.stamp_ns);
    return scan;
  }

  std::optional<Labels> readLabels(std::size_t i) const override {
    if (!labelled_) return std::nullopt;
    PcdCloud cloud = load(i);
    if (cloud.points.labels.empty()) failInFile(files_[i].string(), "has no label field");
    return std::move(cloud.points.labels);
  }

 private:
  PcdCloud load(std::size_t i) const {
    const auto bytes = readBinaryFile(files_.at(i));
    return parsePcd(bytes.data(), bytes.size(), files_[i].string(),
                    stamps_.empty() ? 0 : stamps_[i]);
  }

  void readStamps() {
    const fs::path times_path = dir_ / "times.txt";
    if (fs::exists(times_path)) {
      const auto times = parseTimes(readTextFile(times_path), times_path.string());
      if (times.size() < files_.size())
        failInFile(times_path.string(), std::to_string(times.size()) + " times for " +
                                            std::to_string(files_.size()) + " scans");
      for (std::size_t i = 0; i < files_.size(); ++i)
        stamps_.push_back(static_cast<std::int64_t>(std::llround(times[i] * 1e9)));
      return;
    }
    for (const auto& f : files_) {
      const auto s = stampFromName(f.stem().string());
      if (!s) {
        stamps_.clear();
        break;
      }
      stamps_.push_back(*s);
    }
    if (stamps_.empty()) {
      for (std::size_t i = 0; i < files_.size(); ++i)
        stamps_.push_back(static_cast<std::int64_t>(i) * 100'000'000);
      info_.notes.push_back("no times.txt and file names are not times: scans assumed 0.1 s apart");
    }
  }

  void readPoses() {
    fs::path poses = dir_ / "poses.txt";
    if (!fs::exists(poses)) poses = dir_ / "trajectory.tum";
    if (!fs::exists(poses)) {
      info_.notes.push_back("no poses.txt or trajectory.tum");
      return;
    }
    const TrajectoryFormat format = guessTrajectoryFormat(poses.string());
    if (format == TrajectoryFormat::Kitti) {
      trajectory_ = readTrajectory(poses.string(), format, stamps_);
      if (trajectory_.size() < files_.size())
        failInFile(poses.string(), "fewer poses than scans: " + std::to_string(trajectory_.size()) +
                                       " poses for " + std::to_string(files_.size()) + " scans");
    } else {
      trajectory_ = readTrajectory(poses.string(), format);
    }
    info_.has_poses = true;
  }

  void chooseSensor(const Scan& first) {
    std::string name;
    const fs::path meta = dir_ / "dynalabel.json";
    if (fs::exists(meta)) {
      try {
        name = nlohmann::json::parse(readTextFile(meta)).value("sensor", "");
      } catch (const nlohmann::json::exception& e) {
        failInFile(meta.string(), std::string("invalid JSON: ") + e.what());
      }
    }
    if (name.empty()) name = detectSensor(first).value_or("os1-64");
    const SensorModel* model = SensorModel::byName(name);
    if (!model) failInFile(meta.string(), "unknown sensor '" + name + "'");
    sensor_ = *model;
    info_.sensor = sensor_.name;
  }

  fs::path dir_;
  std::vector<fs::path> files_;
  std::vector<std::int64_t> stamps_;
  Trajectory trajectory_;
  SensorModel sensor_;
  SequenceInfo info_;
  bool labelled_ = false;
};

}  // namespace

bool looksLikePcdDirectory(const fs::path& path) {
  if (!fs::is_directory(path)) return false;
  for (const auto& e : fs::directory_iterator(path))
    if (e.is_regular_file() && e.path().extension() == ".pcd") return true;
  return false;
}

std::unique_ptr<Sequence> openPcdDirectory(const fs::path& path) {
  return std::make_unique<PcdDirectorySequence>(path);
}

}  // namespace dynalabel::io
