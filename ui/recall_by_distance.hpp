#pragma once
// Recall by distance band as the user reads it, where a set's evaluation is shown.
#include <vector>

#include <QString>

#include "core/evaluation/segmentation_metrics.hpp"

namespace dynalabel::ui {

/// "0.5-5 m 0.48, 5-10 m 0.84, ...", in the interface's language; empty without bands.
QString recallByDistance(const std::vector<evaluation::RangeBandConfusion>& bands);

}  // namespace dynalabel::ui
