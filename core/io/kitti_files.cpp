#include "core/io/kitti_files.hpp"

#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/text_parse.hpp"

namespace dynalabel::io {
namespace {

template <typename T>
T loadLittleEndian(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));  // x86-64 and aarch64 are little-endian
  return value;
}

Pose poseFromRow12(const std::vector<double>& v) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) p.matrix()(r, c) = v[static_cast<std::size_t>(r * 4 + c)];
  return p;
}

void appendRow12(std::ostringstream& out, const Pose& p) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) out << (r || c ? " " : "") << p.matrix()(r, c);
}

bool isCommentOrBlank(std::string_view line) {
  line = trim(line);
  return line.empty() || line.front() == '#';
}

}  // namespace

Scan parseVelodyneBin(const std::uint8_t* data, std::size_t size, const std::string& name) {
  constexpr std::size_t kStride = 4 * sizeof(float);
  if (size % kStride != 0)
    failAtOffset(name, size - size % kStride,
                 "truncated: " + std::to_string(size) + " bytes is not a whole number of " +
                     "16-byte points");
  const std::size_t n = size / kStride;
  Scan scan;
  scan.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = data + i * kStride;
    const float x = loadLittleEndian<float>(p);
    const float y = loadLittleEndian<float>(p + 4);
    const float z = loadLittleEndian<float>(p + 8);
    const float intensity = loadLittleEndian<float>(p + 12);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(intensity))
      failAtOffset(name, i * kStride, "point " + std::to_string(i) + " is not finite");
    scan.xyz[i] = {x, y, z};
    scan.intensity[i] = intensity;
  }
  return scan;
}

std::vector<std::uint8_t> encodeVelodyneBin(const Scan& scan) {
  std::vector<std::uint8_t> bytes(scan.size() * 16);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const float v[4] = {scan.xyz[i].x(), scan.xyz[i].y(), scan.xyz[i].z(), scan.intensity[i]};
    std::memcpy(bytes.data() + i * 16, v, 16);
  }
  return bytes;
}

Labels parseLabelFile(const std::uint8_t* data, std::size_t size, const std::string& name,
                      std::optional<std::size_t> expected_points) {
  if (size % 4 != 0)
    failAtOffset(
        name, size - size % 4,
        "truncated: " + std::to_string(size) + " bytes is not a whole number of uint32 labels");
  const std::size_t n = size / 4;
  if (expected_points && n != *expected_points)
    failInFile(name, std::to_string(n) + " labels for a scan of " +
                         std::to_string(*expected_points) + " points");
  Labels labels(n);
  if (n > 0) std::memcpy(labels.data(), data, n * 4);
  return labels;
}

std::vector<Pose> parseKittiPoses(std::string_view text, const std::string& name) {
  std::vector<Pose> poses;
  const auto lines = splitLines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (isCommentOrBlank(lines[k])) continue;
    const auto values = parseDoubles(lines[k]);
    if (!values || values->size() != 12)
      failAtLine(name, k + 1, "expected 12 numbers (a 3x4 pose matrix)");
    Pose p = poseFromRow12(*values);
    const double det = p.linear().determinant();
    if (std::abs(det - 1.0) > 1e-3)
      failAtLine(name, k + 1,
                 "rotation part is not a rotation (determinant " + std::to_string(det) + ")");
    poses.push_back(p);
  }
  return poses;
}

std::string formatKittiPoses(const std::vector<Pose>& poses) {
  std::ostringstream out;
  out << std::setprecision(9) << std::scientific;
  for (const Pose& p : poses) {
    appendRow12(out, p);
    out << '\n';
  }
  return out.str();
}

std::optional<Pose> parseKittiCalibTr(std::string_view text, const std::string& name) {
  const auto lines = splitLines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string_view line = trim(lines[k]);
    if (line.substr(0, 3) != "Tr:") continue;
    const auto values = parseDoubles(line.substr(3));
    if (!values || values->size() != 12) failAtLine(name, k + 1, "Tr needs 12 numbers");
    return poseFromRow12(*values);
  }
  return std::nullopt;
}

std::string formatKittiCalib(const Pose& tr) {
  std::ostringstream out;
  out << std::setprecision(12) << std::scientific << "Tr: ";
  appendRow12(out, tr);
  out << '\n';
  return out.str();
}

std::vector<double> parseTimes(std::string_view text, const std::string& name) {
  std::vector<double> times;
  const auto lines = splitLines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (isCommentOrBlank(lines[k])) continue;
    const auto t = parseDouble(lines[k]);
    if (!t) failAtLine(name, k + 1, "expected one time in seconds");
    if (!times.empty() && *t <= times.back()) failAtLine(name, k + 1, "times must increase");
    times.push_back(*t);
  }
  return times;
}

std::string formatTimes(const std::vector<double>& seconds) {
  std::ostringstream out;
  out << std::setprecision(6) << std::scientific;
  for (double t : seconds) out << t << '\n';
  return out.str();
}

void parsePointInfo(const std::uint8_t* data, std::size_t size, const std::string& name,
                    Scan& scan) {
  if (size % 8 != 0)
    failAtOffset(name, size - size % 8, "truncated: not a whole number of 8-byte records");
  if (size / 8 != scan.size())
    failInFile(name, std::to_string(size / 8) + " records for a scan of " +
                         std::to_string(scan.size()) + " points");
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const std::uint8_t* p = data + i * 8;
    scan.ring[i] = loadLittleEndian<std::uint16_t>(p);
    scan.column[i] = loadLittleEndian<std::uint16_t>(p + 2);
    const float t = loadLittleEndian<float>(p + 4);
    if (!std::isfinite(t)) failAtOffset(name, i * 8 + 4, "time is not finite");
    scan.time[i] = t;
  }
}

std::vector<std::uint8_t> encodePointInfo(const Scan& scan) {
  std::vector<std::uint8_t> bytes(scan.size() * 8);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    std::memcpy(bytes.data() + i * 8, &scan.ring[i], 2);
    std::memcpy(bytes.data() + i * 8 + 2, &scan.column[i], 2);
    std::memcpy(bytes.data() + i * 8 + 4, &scan.time[i], 4);
  }
  return bytes;
}

}  // namespace dynalabel::io
