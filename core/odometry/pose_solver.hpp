#pragma once
// Gauss-Newton on a rigid transform from point-to-line and point-to-plane constraints, with a
// Huber kernel and LOAM's treatment of degeneracy: directions the constraints do not observe
// (a corridor's axis, an open field's yaw) are left unchanged instead of drifting on noise.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/pose.hpp"

namespace dynalabel::odometry {

/// `source` (moving frame) should lie on the line through `point` along unit `direction`.
struct LineConstraint {
  Eigen::Vector3d source;
  Eigen::Vector3d point;
  Eigen::Vector3d direction;
};

/// `source` should lie on the plane n.x + offset = 0 (unit n).
struct PlaneConstraint {
  Eigen::Vector3d source;
  Eigen::Vector3d normal;
  double offset = 0.0;
};

struct Constraints {
  std::vector<LineConstraint> lines;
  std::vector<PlaneConstraint> planes;
  void clear() {
    lines.clear();
    planes.clear();
  }
  std::size_t size() const { return lines.size() + planes.size(); }
};

struct SolverStep {
  Pose pose = Pose::Identity();  ///< the updated transform (target <- source)
  double update_norm = 0.0;      ///< |xi| of this step
  double rms_m = 0.0;            ///< residual before the step
  bool degenerate = false;       ///< a direction was left unobserved
};

/// One Gauss-Newton step from `pose`. `huber_m` bounds the influence of a residual;
/// `degeneracy_ratio`: eigen-directions of the information matrix below this fraction of the
/// largest are not updated.
SolverStep gaussNewtonStep(const Constraints& constraints, const Pose& pose, double huber_m,
                           double degeneracy_ratio = 1e-3);

/// Pairs each edge and plane point, carried into the target frame by `to_target`, with the
/// target's line or plane that `finder` (line(x, LineConstraint&), plane(x, PlaneConstraint&))
/// finds near it; the points as given are the constraints' sources.
template <class Finder>
void collectConstraints(Finder& finder, const std::vector<Eigen::Vector3f>& edges,
                        const std::vector<Eigen::Vector3f>& planes,
                        const Eigen::Isometry3f& to_target, Constraints& out) {
  out.clear();
  LineConstraint line;
  for (const auto& p : edges)
    if (finder.line(to_target * p, line)) {
      line.source = p.cast<double>();
      out.lines.push_back(line);
    }
  PlaneConstraint plane;
  for (const auto& p : planes)
    if (finder.plane(to_target * p, plane)) {
      plane.source = p.cast<double>();
      out.planes.push_back(plane);
    }
}

/// Distance from `x` to the line (point, unit direction) and to the plane.
double distanceToLine(const Eigen::Vector3d& x, const LineConstraint& line);
double distanceToPlane(const Eigen::Vector3d& x, const PlaneConstraint& plane);

}  // namespace dynalabel::odometry
