#pragma once
// The /tf and /tf_static transforms of a bag as a tree of frames, for looking up the pose of
// one frame in another at any time (interpolated per edge, composed along the tree).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/trajectory.hpp"

namespace dynalabel::io {

class TransformTree {
 public:
  /// parent <- child at `stamp_ns`; static transforms hold at all times.
  void add(const std::string& parent, const std::string& child, std::int64_t stamp_ns,
           const Pose& parent_from_child, bool is_static);

  /// Pose of `child` in `parent` (parent <- child) at `stamp_ns`, or nullopt when the frames
  /// are not connected or a moving edge has no samples near that time.
  std::optional<Pose> lookup(const std::string& parent, const std::string& child,
                             std::int64_t stamp_ns) const;

  /// The trajectory of `child` in `parent`, sampled at every stamp of the moving edges between
  /// them. Throws Error naming the known frames when they are not connected.
  Trajectory trajectory(const std::string& parent, const std::string& child) const;

  std::vector<std::string> frames() const;

 private:
  struct Edge {
    std::string parent;
    std::vector<StampedPose> samples;  // unsorted while loading
    bool is_static = false;
    mutable std::optional<Trajectory> sorted;
  };
  std::vector<std::string> pathToRoot(const std::string& frame) const;
  std::optional<Pose> rootFrom(const std::string& frame, const std::string& root,
                               std::int64_t stamp_ns) const;
  const Trajectory& edgeTrajectory(const Edge& edge) const;

  std::map<std::string, Edge> edges_;  // child -> edge to its parent
};

}  // namespace dynalabel::io
