#pragma once
// The files of the SemanticKITTI layout, parsed from memory so every parser can be fuzzed.
// Each parser names the file and the line or byte offset of the first problem it finds.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/scan/labels.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::io {

/// velodyne/*.bin: float32 x, y, z, intensity per point. Only xyz and intensity are filled.
Scan parseVelodyneBin(const std::uint8_t* data, std::size_t size, const std::string& name);
std::vector<std::uint8_t> encodeVelodyneBin(const Scan& scan);

/// labels/*.label: uint32 per point; `expected_points` checks the count against the scan.
Labels parseLabelFile(const std::uint8_t* data, std::size_t size, const std::string& name,
                      std::optional<std::size_t> expected_points);

/// poses.txt: one 3x4 row-major matrix (12 numbers) per line.
std::vector<Pose> parseKittiPoses(std::string_view text, const std::string& name);
std::string formatKittiPoses(const std::vector<Pose>& poses);

/// calib.txt: the "Tr:" line (LiDAR to camera 0). nullopt when the file has no Tr line.
std::optional<Pose> parseKittiCalibTr(std::string_view text, const std::string& name);
std::string formatKittiCalib(const Pose& tr);

/// times.txt: one time in seconds per line.
std::vector<double> parseTimes(std::string_view text, const std::string& name);
std::string formatTimes(const std::vector<double>& seconds);

/// point_info/*.bin (dynalabel's side-car): uint16 ring, uint16 column, float32 time per point.
void parsePointInfo(const std::uint8_t* data, std::size_t size, const std::string& name,
                    Scan& scan);
std::vector<std::uint8_t> encodePointInfo(const Scan& scan);

}  // namespace dynalabel::io
