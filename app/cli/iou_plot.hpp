#pragma once
// The IoU of every scan of one sequence as a PNG line plot (`report`), drawn with Qt's raster
// painter without a display. Built only where Qt is (DYNALABEL_HAS_QT_PLOT).
#include <string>
#include <utility>
#include <vector>

namespace dynalabel::cli {

/// Draws IoU (0..1) over scan numbers with the mean as a dashed line; throws Error when the
/// file cannot be written.
void writeIouPlot(const std::string& path, const std::string& title,
                  const std::vector<std::pair<std::size_t, double>>& iou_per_scan);

}  // namespace dynalabel::cli
