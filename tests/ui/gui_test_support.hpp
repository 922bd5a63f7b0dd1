#pragma once
// Helpers the widget tests share.
#include <cstddef>

#include "core/scan/labels.hpp"
#include "ui/session/project_session.hpp"

namespace dynalabel::test {

/// A point of the shown scan that is static now and drawn in the range image, 4 m to
/// `max_range_m` from the sensor and above its feet: one a test can paint in either view.
/// 0 when there is none.
inline std::size_t staticPoint(const ui::ProjectSession& session, float max_range_m) {
  const auto data = session.scanData();
  const auto& labels = session.labels();
  for (std::size_t i = 0; i < data->scan.size(); ++i) {
    const float r = data->scan.range(i);
    if (r > 4.0f && r < max_range_m && data->world[i].z() > data->sensor.z() - 1.0f &&
        label::classOf(labels[i]) == label::kStatic &&
        data->image.index(data->scan.ring[i], data->scan.column[i]) == static_cast<std::int32_t>(i))
      return i;
  }
  return 0;
}

}  // namespace dynalabel::test
