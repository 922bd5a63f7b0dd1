#include "core/registration/point_kd_tree.hpp"

#include <nanoflann.hpp>

namespace dynalabel::registration {
namespace {

struct CloudAdaptor {
  const std::vector<Eigen::Vector3f>* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                        CloudAdaptor, 3, std::uint32_t>;

}  // namespace

struct PointKdTree::Impl {
  std::vector<Eigen::Vector3f> points;
  CloudAdaptor adaptor{&points};
  KdTree tree{3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)};
  explicit Impl(std::vector<Eigen::Vector3f> p) : points(std::move(p)) {
    if (!points.empty()) tree.buildIndex();
  }
};

PointKdTree::PointKdTree() : PointKdTree(std::vector<Eigen::Vector3f>{}) {}
PointKdTree::PointKdTree(std::vector<Eigen::Vector3f> points)
    : impl_(std::make_unique<Impl>(std::move(points))) {}
PointKdTree::~PointKdTree() = default;
PointKdTree::PointKdTree(PointKdTree&&) noexcept = default;
PointKdTree& PointKdTree::operator=(PointKdTree&&) noexcept = default;

std::size_t PointKdTree::size() const {
  return impl_->points.size();
}
const Eigen::Vector3f& PointKdTree::point(std::size_t i) const {
  return impl_->points[i];
}
const std::vector<Eigen::Vector3f>& PointKdTree::points() const {
  return impl_->points;
}

std::int64_t PointKdTree::nearest(const Eigen::Vector3f& p, float max_distance) const {
  if (impl_->points.empty()) return -1;
  std::uint32_t index = 0;
  float d2 = 0.0f;
  nanoflann::KNNResultSet<float, std::uint32_t> result(1);
  result.init(&index, &d2);
  impl_->tree.findNeighbors(result, p.data(), nanoflann::SearchParams());
  return d2 <= max_distance * max_distance ? static_cast<std::int64_t>(index) : -1;
}

std::size_t PointKdTree::knn(const Eigen::Vector3f& p, std::size_t k,
                             std::vector<std::uint32_t>& indices,
                             std::vector<float>& squared_distances) const {
  indices.resize(k);
  squared_distances.resize(k);
  const std::size_t found =
      impl_->points.empty()
          ? 0
          : impl_->tree.knnSearch(p.data(), k, indices.data(), squared_distances.data());
  indices.resize(found);
  squared_distances.resize(found);
  return found;
}

}  // namespace dynalabel::registration
