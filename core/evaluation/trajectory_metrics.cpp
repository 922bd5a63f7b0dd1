#include "core/evaluation/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace dynalabel::evaluation {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::vector<double> pathDistances(const std::vector<Pose>& poses) {
  std::vector<double> d(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i)
    d[i] = d[i - 1] + (poses[i].translation() - poses[i - 1].translation()).norm();
  return d;
}

SegmentErrors segmentErrors(const std::vector<Pose>& est, const std::vector<Pose>& gt,
                            const std::vector<double>& dist, double length, std::size_t step) {
  SegmentErrors s;
  s.length_m = length;
  double t_sum = 0.0, r_sum = 0.0;
  std::size_t last = 0;
  for (std::size_t first = 0; first < gt.size(); first += step) {
    // The first pose farther along the path than `length` (KITTI's definition).
    last = std::max(last, first);
    while (last < gt.size() && dist[last] <= dist[first] + length) ++last;
    if (last >= gt.size()) break;
    const Pose error =
        (gt[first].inverse() * gt[last]).inverse() * (est[first].inverse() * est[last]);
    t_sum += error.translation().norm() / length;
    r_sum += rotationAngle(error) / length;
    ++s.segments;
  }
  if (s.segments) {
    s.translation_percent = 100.0 * t_sum / static_cast<double>(s.segments);
    s.rotation_deg_per_m = kRadToDeg * r_sum / static_cast<double>(s.segments);
  }
  return s;
}

}  // namespace

std::vector<double> paperSegmentLengths() {
  return {0.5, 1.0, 2.0, 20.0};
}
std::vector<double> kittiSegmentLengths() {
  return {100, 200, 300, 400, 500, 600, 700, 800};
}

AssociatedPoses associate(const Trajectory& estimate, const Trajectory& truth, bool by_index) {
  AssociatedPoses out;
  if (by_index) {
    if (estimate.size() > truth.size())
      fail("the estimate has " + std::to_string(estimate.size()) +
           " poses, the ground truth only " + std::to_string(truth.size()));
    for (std::size_t i = 0; i < estimate.size(); ++i) {
      out.estimate.push_back(estimate[i].pose);
      out.truth.push_back(truth[i].pose);
    }
    return out;
  }
  for (const auto& p : estimate.poses())
    if (const auto t = truth.at(p.stamp_ns, 0)) {
      out.estimate.push_back(p.pose);
      out.truth.push_back(*t);
    }
  return out;
}

Pose alignRigid(const std::vector<Pose>& estimate, const std::vector<Pose>& truth) {
  const auto n = static_cast<Eigen::Index>(estimate.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    src.col(i) = estimate[static_cast<std::size_t>(i)].translation();
    dst.col(i) = truth[static_cast<std::size_t>(i)].translation();
  }
  Pose out = Pose::Identity();
  if (n >= 3)
    out.matrix() = Eigen::umeyama(src, dst, false);
  else if (n > 0)
    out.translation() = dst.col(0) - src.col(0);
  return out;
}

TrajectoryErrors evaluatePoses(const std::vector<Pose>& est, const std::vector<Pose>& gt,
                               const TrajectoryEvalOptions& options) {
  if (est.size() != gt.size()) fail("evaluatePoses needs pairs of poses");
  if (est.size() < 2) fail("fewer than two poses match between the estimate and the ground truth");
  TrajectoryErrors e;
  e.matched_poses = est.size();
  const auto dist = pathDistances(gt);
  e.path_length_m = dist.back();
  std::size_t lengths_used = 0;
  for (const double length : options.segment_lengths_m) {
    if (length <= 0.0) fail("segment lengths must be positive");
    e.segments.push_back(
        segmentErrors(est, gt, dist, length, std::max<std::size_t>(1, options.start_step)));
    if (e.segments.back().segments) {
      e.mean_translation_percent += e.segments.back().translation_percent;
      e.mean_rotation_deg_per_m += e.segments.back().rotation_deg_per_m;
      ++lengths_used;
    }
  }
  if (lengths_used) {
    e.mean_translation_percent /= static_cast<double>(lengths_used);
    e.mean_rotation_deg_per_m /= static_cast<double>(lengths_used);
  }
  const Pose align = alignRigid(est, gt);
  double sq = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double d = ((align * est[i]).translation() - gt[i].translation()).norm();
    sq += d * d;
    e.ate_mean_m += d;
    e.ate_max_m = std::max(e.ate_max_m, d);
  }
  e.ate_rmse_m = std::sqrt(sq / static_cast<double>(est.size()));
  e.ate_mean_m /= static_cast<double>(est.size());
  double mapping_sum = 0.0, other_sum = 0.0;
  std::size_t mapping_n = 0, other_n = 0;
  for (std::size_t i = 1; i < est.size(); ++i) {
    const Pose error = (gt[i - 1].inverse() * gt[i]).inverse() * (est[i - 1].inverse() * est[i]);
    const double d = error.translation().norm();
    if (options.mapping_period && i % options.mapping_period == 0) {
      mapping_sum += d;
      ++mapping_n;
    } else {
      other_sum += d;
      ++other_n;
    }
  }
  if (mapping_n) e.mapping_step_error_mean_m = mapping_sum / static_cast<double>(mapping_n);
  if (other_n) e.other_step_error_mean_m = other_sum / static_cast<double>(other_n);
  return e;
}

TrajectoryErrors evaluateTrajectory(const Trajectory& estimate, const Trajectory& truth,
                                    const TrajectoryEvalOptions& options) {
  const AssociatedPoses pairs = associate(estimate, truth, options.match_by_index);
  return evaluatePoses(pairs.estimate, pairs.truth, options);
}

nlohmann::json toJson(const TrajectoryErrors& e) {
  nlohmann::json j;
  j["matched_poses"] = e.matched_poses;
  j["path_length_m"] = e.path_length_m;
  j["mean_translation_percent"] = e.mean_translation_percent;
  j["mean_rotation_deg_per_m"] = e.mean_rotation_deg_per_m;
  j["ate_rmse_m"] = e.ate_rmse_m;
  j["ate_mean_m"] = e.ate_mean_m;
  j["ate_max_m"] = e.ate_max_m;
  j["mapping_step_error_mean_m"] = e.mapping_step_error_mean_m;
  j["other_step_error_mean_m"] = e.other_step_error_mean_m;
  j["segments"] = nlohmann::json::array();
  for (const auto& s : e.segments)
    j["segments"].push_back({{"length_m", s.length_m},
                             {"segments", s.segments},
                             {"translation_percent", s.translation_percent},
                             {"rotation_deg_per_m", s.rotation_deg_per_m}});
  return j;
}

}  // namespace dynalabel::evaluation
