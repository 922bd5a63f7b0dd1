#pragma once
// The SemanticKITTI layout: sequences/SS/{velodyne/*.bin, labels/*.label, poses.txt, calib.txt,
// times.txt}. dynalabel adds two optional files the SemanticKITTI tools ignore:
// point_info/*.bin (exact ring, column and time per point) and dynalabel.json (sensor name).
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/scan/sequence.hpp"

namespace dynalabel::io {

/// True when `path` is a sequence folder (holds velodyne/) or a dataset root holding one.
bool looksLikeSemanticKitti(const std::filesystem::path& path);

std::unique_ptr<Sequence> openSemanticKitti(const std::filesystem::path& path);

class SemanticKittiWriter {
 public:
  struct Options {
    bool write_point_info = true;  ///< exact ring/column/time side-car
    bool write_velodyne = true;    ///< false: labels only (for an existing sequence)
  };
  /// Creates the folders; `dir` becomes the sequence folder (holding velodyne/, labels/, ...).
  SemanticKittiWriter(std::filesystem::path dir, std::string sensor, Options options);

  /// Writes scan `index` (file name %06d). Labels are optional; their count must match.
  /// Safe to call from several threads at once for different indices.
  void writeScan(std::size_t index, const Scan& scan, const Labels* labels);
  /// Writes poses.txt (identity calibration), times.txt, calib.txt and dynalabel.json for the
  /// scans written so far, in index order.
  void finish();

  static std::string scanName(std::size_t index);

 private:
  std::filesystem::path dir_;
  std::string sensor_;
  Options options_;
  std::mutex poses_mutex_;  ///< guards poses_ (writeScan runs on worker threads)
  std::vector<std::pair<std::size_t, StampedPose>> poses_;
};

}  // namespace dynalabel::io
