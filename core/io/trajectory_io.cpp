#include "core/io/trajectory_io.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/text_parse.hpp"
#include "core/io/kitti_files.hpp"

namespace dynalabel::io {

Trajectory parseTumTrajectory(std::string_view text, const std::string& name) {
  std::vector<StampedPose> poses;
  const auto lines = splitLines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string_view line = trim(lines[k]);
    if (line.empty() || line.front() == '#') continue;
    const auto v = parseDoubles(line);
    if (!v || v->size() != 8)
      failAtLine(name, k + 1, "expected 8 numbers: stamp tx ty tz qx qy qz qw");
    Eigen::Quaterniond q((*v)[7], (*v)[4], (*v)[5], (*v)[6]);
    if (std::abs(q.norm() - 1.0) > 1e-2) failAtLine(name, k + 1, "quaternion is not unit length");
    StampedPose sp;
    sp.stamp_ns = static_cast<std::int64_t>(std::llround((*v)[0] * 1e9));
    sp.pose.linear() = q.normalized().toRotationMatrix();
    sp.pose.translation() = Eigen::Vector3d((*v)[1], (*v)[2], (*v)[3]);
    if (!poses.empty() && sp.stamp_ns <= poses.back().stamp_ns)
      failAtLine(name, k + 1, "stamps must increase");
    poses.push_back(sp);
  }
  return Trajectory(std::move(poses));
}

std::string formatTumTrajectory(const Trajectory& trajectory) {
  std::ostringstream out;
  out << std::fixed;
  for (const auto& sp : trajectory.poses()) {
    const Eigen::Quaterniond q(sp.pose.rotation());
    const auto& t = sp.pose.translation();
    out << std::setprecision(9) << static_cast<double>(sp.stamp_ns) * 1e-9 << ' '
        << std::setprecision(9) << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' '
        << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

Trajectory readTrajectory(const std::string& path, TrajectoryFormat format,
                          const std::vector<std::int64_t>& stamps_ns) {
  const std::string text = readTextFile(path);
  if (format == TrajectoryFormat::Tum) return parseTumTrajectory(text, path);
  const auto poses = parseKittiPoses(text, path);
  if (!stamps_ns.empty() && stamps_ns.size() < poses.size())
    failInFile(path, std::to_string(poses.size()) + " poses but only " +
                         std::to_string(stamps_ns.size()) + " stamps");
  std::vector<StampedPose> stamped;
  for (std::size_t i = 0; i < poses.size(); ++i)
    stamped.push_back(
        {stamps_ns.empty() ? static_cast<std::int64_t>(i) * 100'000'000 : stamps_ns[i], poses[i]});
  return Trajectory(std::move(stamped));
}

void writeTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format) {
  if (format == TrajectoryFormat::Tum) {
    writeFileAtomically(path, formatTumTrajectory(trajectory));
    return;
  }
  std::vector<Pose> poses;
  for (const auto& sp : trajectory.poses()) poses.push_back(sp.pose);
  writeFileAtomically(path, formatKittiPoses(poses));
}

TrajectoryFormat parseTrajectoryFormat(std::string_view name) {
  if (name == "kitti") return TrajectoryFormat::Kitti;
  if (name == "tum") return TrajectoryFormat::Tum;
  fail("unknown trajectory format '" + std::string(name) + "' (expected kitti or tum)");
}

TrajectoryFormat outputTrajectoryFormat(const std::string& path) {
  return path.size() >= 4 && path.substr(path.size() - 4) == ".tum" ? TrajectoryFormat::Tum
                                                                    : TrajectoryFormat::Kitti;
}

TrajectoryFormat guessTrajectoryFormat(const std::string& path) {
  if (outputTrajectoryFormat(path) == TrajectoryFormat::Tum) return TrajectoryFormat::Tum;
  const std::string text = readTextFile(path);
  for (const auto line : splitLines(text)) {
    const std::string_view l = trim(line);
    if (l.empty() || l.front() == '#') continue;
    const auto v = parseDoubles(l);
    if (v && v->size() == 8) return TrajectoryFormat::Tum;
    return TrajectoryFormat::Kitti;
  }
  return TrajectoryFormat::Kitti;
}

}  // namespace dynalabel::io
