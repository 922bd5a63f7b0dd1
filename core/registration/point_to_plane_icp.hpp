#pragma once
// Point-to-plane ICP with a robust kernel: aligns a source cloud to a target cloud whose
// normals are estimated from local neighbourhoods.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose.hpp"

namespace dynalabel::registration {

/// A target cloud prepared for nearest-neighbour queries, with a normal per point.
class PlanarTarget {
 public:
  explicit PlanarTarget(std::vector<Eigen::Vector3f> points, int normal_neighbours = 8);
  ~PlanarTarget();
  PlanarTarget(PlanarTarget&&) noexcept;
  PlanarTarget& operator=(PlanarTarget&&) noexcept;

  std::size_t size() const;
  /// Nearest point within `max_distance`: its index, or -1.
  std::int64_t nearest(const Eigen::Vector3f& p, float max_distance) const;
  const Eigen::Vector3f& point(std::size_t i) const;
  const Eigen::Vector3f& normal(std::size_t i) const;
  /// False where the neighbourhood is not planar enough to define a normal.
  bool hasNormal(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct IcpOptions {
  int max_iterations = 20;
  float max_correspondence_m = 1.0f;  ///< first iterations; shrinks to `final_correspondence_m`
  float final_correspondence_m = 0.3f;
  float huber_m = 0.1f;
  double converged_translation_m = 1e-4;
};

struct IcpResult {
  Pose target_from_source = Pose::Identity();
  std::size_t correspondences = 0;
  double rms_m = 0.0;
  int iterations = 0;
  /// Smallest over largest eigenvalue of the translational information: near 0 when the scene
  /// leaves a direction unconstrained (a single wall, a long corridor).
  double translation_conditioning = 0.0;
};

IcpResult alignPointToPlane(const std::vector<Eigen::Vector3f>& source, const PlanarTarget& target,
                            const Pose& initial, const IcpOptions& options = {});

}  // namespace dynalabel::registration
