#include "core/io/rosbag/transform_tree.hpp"

#include <algorithm>
#include <set>

#include "core/common/error.hpp"

namespace dynalabel::io {

void TransformTree::add(const std::string& parent, const std::string& child, std::int64_t stamp_ns,
                        const Pose& parent_from_child, bool is_static) {
  Edge& edge = edges_[child];
  if (!edge.samples.empty() && edge.parent != parent)
    fail("frame '" + child + "' has two parents: '" + edge.parent + "' and '" + parent + "'");
  edge.parent = parent;
  edge.is_static = edge.is_static || is_static;
  if (is_static)
    edge.samples.assign(1, {0, parent_from_child});
  else
    edge.samples.push_back({stamp_ns, parent_from_child});
  edge.sorted.reset();
}

const Trajectory& TransformTree::edgeTrajectory(const Edge& edge) const {
  if (!edge.sorted) {
    auto samples = edge.samples;
    std::sort(samples.begin(), samples.end(),
              [](const StampedPose& a, const StampedPose& b) { return a.stamp_ns < b.stamp_ns; });
    samples.erase(std::unique(samples.begin(), samples.end(),
                              [](const StampedPose& a, const StampedPose& b) {
                                return a.stamp_ns == b.stamp_ns;
                              }),
                  samples.end());
    edge.sorted = Trajectory(std::move(samples));
  }
  return *edge.sorted;
}

std::vector<std::string> TransformTree::pathToRoot(const std::string& frame) const {
  std::vector<std::string> path{frame};
  std::set<std::string> seen{frame};
  for (auto it = edges_.find(frame); it != edges_.end(); it = edges_.find(it->second.parent)) {
    if (!seen.insert(it->second.parent).second)
      fail("transform tree has a cycle at '" + frame + "'");
    path.push_back(it->second.parent);
  }
  return path;
}

std::optional<Pose> TransformTree::rootFrom(const std::string& frame, const std::string& root,
                                            std::int64_t stamp_ns) const {
  Pose pose = Pose::Identity();
  std::string current = frame;
  while (current != root) {
    const auto it = edges_.find(current);
    if (it == edges_.end()) return std::nullopt;
    const Edge& edge = it->second;
    std::optional<Pose> step;
    if (edge.is_static)
      step = edge.samples.front().pose;
    else
      step = edgeTrajectory(edge).at(stamp_ns, 200'000'000);
    if (!step) return std::nullopt;
    pose = *step * pose;
    current = edge.parent;
  }
  return pose;
}

std::optional<Pose> TransformTree::lookup(const std::string& parent, const std::string& child,
                                          std::int64_t stamp_ns) const {
  const auto up_child = pathToRoot(child);
  const auto up_parent = pathToRoot(parent);
  // The first frame above `child` that is also above `parent` joins the two.
  const auto join =
      std::find_first_of(up_child.begin(), up_child.end(), up_parent.begin(), up_parent.end());
  if (join == up_child.end()) return std::nullopt;
  const auto a = rootFrom(child, *join, stamp_ns);
  const auto b = rootFrom(parent, *join, stamp_ns);
  if (!a || !b) return std::nullopt;
  return b->inverse() * *a;
}

Trajectory TransformTree::trajectory(const std::string& parent, const std::string& child) const {
  const auto up_child = pathToRoot(child);
  const auto up_parent = pathToRoot(parent);
  const auto join =
      std::find_first_of(up_child.begin(), up_child.end(), up_parent.begin(), up_parent.end());
  if (join == up_child.end()) {
    std::string names;
    for (const auto& f : frames()) names += (names.empty() ? "" : ", ") + f;
    fail("no transform from '" + parent + "' to '" + child + "' in /tf (frames: " + names + ")");
  }
  std::set<std::int64_t> stamps;
  for (const auto* path : {&up_child, &up_parent})
    for (const auto& frame : *path) {
      const auto it = edges_.find(frame);
      if (it == edges_.end() || frame == *join) break;
      if (!it->second.is_static)
        for (const auto& s : it->second.samples) stamps.insert(s.stamp_ns);
    }
  std::vector<StampedPose> poses;
  for (const auto stamp : stamps)
    if (auto p = lookup(parent, child, stamp)) poses.push_back({stamp, *p});
  return Trajectory(std::move(poses));
}

std::vector<std::string> TransformTree::frames() const {
  std::set<std::string> names;
  for (const auto& [child, edge] : edges_) {
    names.insert(child);
    names.insert(edge.parent);
  }
  return {names.begin(), names.end()};
}

}  // namespace dynalabel::io
