#include "core/evaluation/travelled_objects.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include <Eigen/Core>

namespace dynalabel::evaluation {

std::set<Label> objectsThatTravel(const Sequence& sequence, const TruthLookup& truth,
                                  double min_travel_m) {
  std::map<Label, std::vector<Eigen::Vector3d>> centroids;  // per object, one per scan
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const auto labels = truth(i);
    if (!labels) continue;
    const Scan scan = sequence.readScan(i);
    std::map<Label, std::pair<Eigen::Vector3d, std::size_t>> sums;
    for (std::size_t k = 0; k < labels->size() && k < scan.size(); ++k) {
      if (!label::isMoving((*labels)[k]) || !scan.hasReturn(k)) continue;
      auto& [sum, n] = sums[(*labels)[k]];
      if (n == 0) sum.setZero();
      sum += scan.pose * scan.xyz[k].cast<double>();
      ++n;
    }
    for (const auto& [object, s] : sums)
      centroids[object].push_back(s.first / static_cast<double>(s.second));
  }
  std::set<Label> travelled;
  for (const auto& [object, path] : centroids) {
    double farthest = 0.0;
    for (const auto& c : path) farthest = std::max(farthest, (c - path.front()).norm());
    if (farthest >= min_travel_m) travelled.insert(object);
  }
  return travelled;
}

}  // namespace dynalabel::evaluation
