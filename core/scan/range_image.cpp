#include "core/scan/range_image.hpp"

#include "core/scan/scan.hpp"

namespace dynalabel {

RangeImage::RangeImage(int rows, int cols)
    : rows_(rows),
      cols_(cols),
      index_(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), kEmpty),
      range_(index_.size(), 0.0f) {}

RangeImage RangeImage::fromScan(const Scan& scan, int rows, int cols) {
  RangeImage image(rows, cols);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.hasReturn(i)) continue;
    const int r = scan.ring[i];
    const int c = scan.column[i];
    if (r >= rows || c >= cols) continue;
    const float range = scan.range(i);
    const std::size_t o = image.offset(r, c);
    if (image.index_[o] == kEmpty) {
      image.index_[o] = static_cast<std::int32_t>(i);
      image.range_[o] = range;
    } else {
      ++image.collisions_;
      if (range < image.range_[o]) {
        image.index_[o] = static_cast<std::int32_t>(i);
        image.range_[o] = range;
      }
    }
  }
  return image;
}

void RangeImage::set(int row, int col, std::int32_t point, float range) {
  index_[offset(row, col)] = point;
  range_[offset(row, col)] = range;
}

std::size_t RangeImage::filledPixels() const {
  std::size_t n = 0;
  for (auto i : index_) n += i != kEmpty ? 1 : 0;
  return n;
}

}  // namespace dynalabel
