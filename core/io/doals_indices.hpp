#pragma once
// DOALS ground truth: indices.csv, one line per annotated scan, "stamp_ns,i1,i2,..." where the
// indices are the dynamic points in the scan's point order.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/scan/labels.hpp"

namespace dynalabel {
struct Scan;
}

namespace dynalabel::io {

using DoalsIndices = std::map<std::int64_t, std::vector<std::uint32_t>>;

DoalsIndices parseDoalsIndices(std::string_view text, const std::string& name);
std::string formatDoalsIndices(const DoalsIndices& indices);

/// Labels of an annotated scan: listed points 251 (moving), other returns 9 (static), points
/// without return 0. Throws Error when an index is outside the scan.
Labels labelsFromIndices(const std::vector<std::uint32_t>& dynamic, const Scan& scan,
                         const std::string& where);
/// The indices of moving points (classes 251..259).
std::vector<std::uint32_t> indicesFromLabels(const Labels& labels);

}  // namespace dynalabel::io
