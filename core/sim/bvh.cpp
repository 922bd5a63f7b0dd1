#include "core/sim/bvh.hpp"

#include <algorithm>

namespace dynalabel::sim {
namespace {
constexpr std::int32_t kLeafSize = 4;
}

Bvh::Bvh(const std::vector<Surface>& surfaces) : surfaces_(&surfaces) {
  std::vector<Aabb> boxes;
  boxes.reserve(surfaces.size());
  for (const auto& s : surfaces) boxes.push_back(bounds(s.shape));
  order_.resize(surfaces.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::int32_t>(i);
  nodes_.reserve(2 * surfaces.size() + 1);
  if (!surfaces.empty()) build(order_, 0, static_cast<std::int32_t>(order_.size()), boxes);
}

std::int32_t Bvh::build(std::vector<std::int32_t>& items, std::int32_t begin, std::int32_t end,
                        const std::vector<Aabb>& boxes) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, centers;
  for (std::int32_t i = begin; i < end; ++i) {
    box.extend(boxes[static_cast<std::size_t>(items[i])]);
    centers.extend(boxes[static_cast<std::size_t>(items[i])].center());
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  // Median split along the widest spread of centres.
  const Eigen::Vector3d extent = centers.hi - centers.lo;
  int axis = 0;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                   [&](std::int32_t a, std::int32_t b) {
                     return boxes[static_cast<std::size_t>(a)].center()[axis] <
                            boxes[static_cast<std::size_t>(b)].center()[axis];
                   });
  const std::int32_t left = build(items, begin, mid, boxes);
  const std::int32_t right = build(items, mid, end, boxes);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

SurfaceHit Bvh::intersect(const Ray& ray, double t_max) const {
  SurfaceHit best;
  if (nodes_.empty()) return best;
  const Eigen::Vector3d inv_dir = ray.direction.cwiseInverse();
  double limit = t_max;
  std::int32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    double t_enter;
    if (!node.box.intersects(ray.origin, inv_dir, limit, t_enter)) continue;
    if (node.left < 0) {
      for (std::int32_t k = node.first; k < node.first + node.count; ++k) {
        const std::int32_t s = order_[static_cast<std::size_t>(k)];
        if (auto h =
                sim::intersect(ray, (*surfaces_)[static_cast<std::size_t>(s)].shape, 1e-6, limit)) {
          limit = h->t;
          best.hit = *h;
          best.surface = s;
        }
      }
      continue;
    }
    // Visit the nearer child first.
    double tl = 0, tr = 0;
    const bool hl =
        nodes_[static_cast<std::size_t>(node.left)].box.intersects(ray.origin, inv_dir, limit, tl);
    const bool hr =
        nodes_[static_cast<std::size_t>(node.right)].box.intersects(ray.origin, inv_dir, limit, tr);
    if (hl && hr) {
      if (tl < tr) {
        stack[top++] = node.right;
        stack[top++] = node.left;
      } else {
        stack[top++] = node.left;
        stack[top++] = node.right;
      }
    } else if (hl) {
      stack[top++] = node.left;
    } else if (hr) {
      stack[top++] = node.right;
    }
  }
  return best;
}

}  // namespace dynalabel::sim
