#include "core/registration/trajectory_refinement.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "core/common/error.hpp"
#include "core/common/parallel.hpp"
#include "core/geometry/voxel_filter.hpp"
#include "core/registration/point_to_plane_icp.hpp"
#include "core/scan/deskew.hpp"
#include "core/scan/sequence_with_trajectory.hpp"

namespace dynalabel::registration {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<Eigen::Vector3f> scanPoints(const Sequence& sequence, std::size_t i,
                                        const RefinementOptions& o) {
  Scan s = sequence.readScan(i);
  deskew(s, sequence.trajectory());
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    const float r = s.range(k);
    if (r >= o.min_range_m && r <= o.max_range_m) pts.push_back(s.xyz[k]);
  }
  return pts;
}

Pose givenPose(const Sequence& sequence, std::size_t i) {
  const auto p = sequence.trajectory().at(sequence.stamp(i));
  if (!p) fail("no pose for scan " + std::to_string(i));
  return *p;
}

/// ICP estimate of pose(i-1)^-1 * pose(i), started from the given relative motion.
std::optional<Pose> icpRelative(const Sequence& sequence, std::size_t i,
                                const RefinementOptions& o) {
  const Pose given = givenPose(sequence, i - 1).inverse() * givenPose(sequence, i);
  PlanarTarget target(voxelDownsample(scanPoints(sequence, i - 1, o), o.target_voxel_m));
  const auto source = voxelDownsample(scanPoints(sequence, i, o), o.source_voxel_m);
  const IcpResult r = alignPointToPlane(source, target, given);
  // Too few matches, or a scene that leaves a direction free: ICP knows no better than the poses.
  if (r.correspondences < 100 || r.translation_conditioning < o.min_conditioning)
    return std::nullopt;
  if ((r.target_from_source.translation() - given.translation()).norm() > o.max_correction_m)
    return std::nullopt;
  return r.target_from_source;
}

struct RelativeCost {
  RelativeCost(const Pose& z, double st, double sr)
      : t(z.translation()), q(z.rotation()), wt(1.0 / st), wr(1.0 / sr) {}
  template <typename T>
  bool operator()(const T* qa, const T* ta, const T* qb, const T* tb, T* res) const {
    // r = Z^-1 (A^-1 B): rotation and translation parts.
    const Eigen::Quaternion<T> QA(qa[3], qa[0], qa[1], qa[2]), QB(qb[3], qb[0], qb[1], qb[2]);
    const Eigen::Matrix<T, 3, 1> TA(ta[0], ta[1], ta[2]), TB(tb[0], tb[1], tb[2]);
    const Eigen::Quaternion<T> rel_q = QA.conjugate() * QB;
    const Eigen::Matrix<T, 3, 1> rel_t = QA.conjugate() * (TB - TA);
    const Eigen::Quaternion<T> err = q.cast<T>().conjugate() * rel_q;
    res[0] = T(2.0 * wr) * err.x();
    res[1] = T(2.0 * wr) * err.y();
    res[2] = T(2.0 * wr) * err.z();
    const Eigen::Matrix<T, 3, 1> et = rel_t - t.cast<T>();
    res[3] = T(wt) * et[0];
    res[4] = T(wt) * et[1];
    res[5] = T(wt) * et[2];
    return true;
  }
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
  double wt, wr;
};

struct PriorCost {
  PriorCost(const Pose& p, double st, double sr)
      : t(p.translation()), q(p.rotation()), wt(1.0 / st), wr(1.0 / sr) {}
  template <typename T>
  bool operator()(const T* qa, const T* ta, T* res) const {
    const Eigen::Quaternion<T> QA(qa[3], qa[0], qa[1], qa[2]);
    const Eigen::Quaternion<T> err = q.cast<T>().conjugate() * QA;
    res[0] = T(2.0 * wr) * err.x();
    res[1] = T(2.0 * wr) * err.y();
    res[2] = T(2.0 * wr) * err.z();
    for (int k = 0; k < 3; ++k) res[3 + k] = T(wt) * (ta[k] - T(t[k]));
    return true;
  }
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
  double wt, wr;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

std::string RefinementReport::summary() const {
  std::ostringstream s;
  s << "pose check: " << pairs_checked << " scan pairs, ICP vs given motion median "
    << median_correction_m * 100.0 << " cm, max " << max_correction_m * 100.0 << " cm; "
    << (refined ? "poses refined" : "poses kept");
  return s.str();
}

double relativeCorrection(const Sequence& sequence, std::size_t i, const RefinementOptions& o) {
  const auto icp = icpRelative(sequence, i, o);
  if (!icp) return 0.0;
  const Pose given = givenPose(sequence, i - 1).inverse() * givenPose(sequence, i);
  return (icp->translation() - given.translation()).norm();
}

namespace {

/// One round: ICP between consecutive scans deskewed with `sequence`'s poses, then the graph.
Trajectory refineOnce(const Sequence& sequence, const Sequence& prior, const RefinementOptions& o,
                      RefinementReport& report, const jobs::JobContext& context,
                      const std::string& stage) {
  const std::size_t n = sequence.size();
  std::vector<Pose> given(n);
  for (std::size_t i = 0; i < n; ++i) given[i] = givenPose(prior, i);
  std::vector<std::optional<Pose>> relative(n);
  std::atomic<std::size_t> done{0};
  parallelFor(n > 0 ? n - 1 : 0, 0, [&](std::size_t k) {
    context.throwIfCancelled();
    relative[k + 1] = icpRelative(sequence, k + 1, o);
    context.report(stage, ++done, n - 1);
  });
  std::vector<double> corrections;
  for (std::size_t i = 1; i < n; ++i)
    if (relative[i])
      corrections.push_back(
          (relative[i]->translation() - (given[i - 1].inverse() * given[i]).translation()).norm());
  report.pairs_checked = corrections.size();
  report.median_correction_m = median(corrections);
  report.max_correction_m =
      corrections.empty() ? 0.0 : *std::max_element(corrections.begin(), corrections.end());

  std::vector<std::array<double, 4>> q(n);
  std::vector<std::array<double, 3>> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Quaterniond r(given[i].rotation());
    q[i] = {r.x(), r.y(), r.z(), r.w()};
    t[i] = {given[i].translation().x(), given[i].translation().y(), given[i].translation().z()};
  }
  ceres::Problem problem;
  for (std::size_t i = 0; i < n; ++i) {
    problem.AddParameterBlock(q[i].data(), 4, new ceres::EigenQuaternionManifold);
    problem.AddParameterBlock(t[i].data(), 3);
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PriorCost, 6, 4, 3>(new PriorCost(
            given[i], o.prior_translation_sigma_m, o.prior_rotation_sigma_deg * kDeg)),
        nullptr, q[i].data(), t[i].data());
    if (i == 0 || !relative[i]) continue;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RelativeCost, 6, 4, 3, 4, 3>(new RelativeCost(
            *relative[i], o.edge_translation_sigma_m, o.edge_rotation_sigma_deg * kDeg)),
        new ceres::HuberLoss(3.0), q[i - 1].data(), t[i - 1].data(), q[i].data(), t[i].data());
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = 50;
  solver.num_threads = resolveThreads(0);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  std::vector<StampedPose> out;
  for (std::size_t i = 0; i < n; ++i) {
    Pose p = Pose::Identity();
    p.linear() =
        Eigen::Quaterniond(q[i][3], q[i][0], q[i][1], q[i][2]).normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(t[i][0], t[i][1], t[i][2]);
    out.push_back({sequence.stamp(i), p});
  }
  report.refined = true;
  return Trajectory(std::move(out));
}

}  // namespace

Trajectory refineTrajectory(const Sequence& sequence, const RefinementOptions& o,
                            RefinementReport& report, const jobs::JobContext& context) {
  // A second round deskews the scans with the first round's poses: wrong poses also bend scans.
  const Trajectory first =
      refineOnce(sequence, sequence, o, report, context, "pose refinement (1/2)");
  const SequenceWithTrajectory better(sequence, first);
  RefinementReport unused;
  return refineOnce(better, sequence, o, unused, context, "pose refinement (2/2)");
}

std::optional<Trajectory> refineTrajectoryIfInconsistent(const Sequence& sequence,
                                                         const RefinementOptions& o,
                                                         RefinementReport& report,
                                                         const jobs::JobContext& context) {
  const std::size_t n = sequence.size();
  std::vector<double> corrections;
  if (n >= 2) {
    const std::size_t samples =
        std::min<std::size_t>(static_cast<std::size_t>(o.auto_samples), n - 1);
    std::vector<std::size_t> pick;
    for (std::size_t k = 0; k < samples; ++k) pick.push_back(1 + k * (n - 1) / samples);
    corrections.resize(pick.size());
    parallelFor(pick.size(), 0,
                [&](std::size_t k) { corrections[k] = relativeCorrection(sequence, pick[k], o); });
  }
  report.pairs_checked = corrections.size();
  report.median_correction_m = median(corrections);
  report.max_correction_m =
      corrections.empty() ? 0.0 : *std::max_element(corrections.begin(), corrections.end());
  if (report.median_correction_m <= o.auto_threshold_m) {
    report.refined = false;
    return std::nullopt;
  }
  return refineTrajectory(sequence, o, report, context);
}

bool isRefinementMode(const std::string& mode) {
  return mode == "auto" || mode == "always" || mode == "never";
}

void checkRefinementMode(const std::string& mode) {
  if (!isRefinementMode(mode)) fail("pose refinement is auto, always or never, not '" + mode + "'");
}

std::optional<Trajectory> refineTrajectoryInMode(const Sequence& sequence, const std::string& mode,
                                                 RefinementReport& report,
                                                 const jobs::JobContext& context) {
  checkRefinementMode(mode);
  if (mode == "never" || sequence.size() < 2) return std::nullopt;
  const RefinementOptions options;
  if (mode == "always") return refineTrajectory(sequence, options, report, context);
  return refineTrajectoryIfInconsistent(sequence, options, report, context);
}

}  // namespace dynalabel::registration
