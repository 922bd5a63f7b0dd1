#include "ui/session/selection.hpp"

#include <algorithm>

namespace dynalabel::ui {

void Selection::add(const std::vector<std::uint32_t>& more) {
  points.insert(points.end(), more.begin(), more.end());
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
}

bool Selection::contains(std::uint32_t i) const {
  return std::binary_search(points.begin(), points.end(), i);
}

}  // namespace dynalabel::ui
