#pragma once
// Compact storage of a scan's labels: runs of equal labels (the common case by far), then zstd.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scan/labels.hpp"

namespace dynalabel::store {

std::vector<std::uint8_t> encodeLabels(const Labels& labels);
/// Throws Error (naming `what`) for data that is not a valid encoding.
Labels decodeLabels(const std::vector<std::uint8_t>& data, const std::string& what);

/// An edit's changes: (index, before, after) per point.
struct PointChange {
  std::uint32_t index = 0;
  Label before = 0;
  Label after = 0;
  bool operator==(const PointChange& o) const {
    return index == o.index && before == o.before && after == o.after;
  }
};
std::vector<std::uint8_t> encodeChanges(const std::vector<PointChange>& changes);
std::vector<PointChange> decodeChanges(const std::vector<std::uint8_t>& data,
                                       const std::string& what);

}  // namespace dynalabel::store
