#pragma once
// Points picked by a tool in the current scan; both views highlight them.
#include <cstdint>
#include <vector>

namespace dynalabel::ui {

struct Selection {
  std::vector<std::uint32_t> points;  ///< sorted, unique
  bool empty() const { return points.empty(); }
  void add(const std::vector<std::uint32_t>& more);
  bool contains(std::uint32_t i) const;
};

}  // namespace dynalabel::ui
