#pragma once
// The range image of a scan: for each pixel (ring, column) the closest point that falls in it.
// Points are placed by their ring/column fields, which every reader fills exactly (Ouster,
// simulator) or recovers (KITTI), so there is one projection for all sensors.
#include <cstdint>
#include <vector>

namespace dynalabel {

struct Scan;

class RangeImage {
 public:
  static constexpr std::int32_t kEmpty = -1;

  RangeImage() = default;
  RangeImage(int rows, int cols);
  static RangeImage fromScan(const Scan& scan, int rows, int cols);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// Index of the point shown at a pixel, or kEmpty.
  std::int32_t index(int row, int col) const { return index_[offset(row, col)]; }
  float range(int row, int col) const { return range_[offset(row, col)]; }
  bool empty(int row, int col) const { return index(row, col) == kEmpty; }
  /// Column index wrapped around the sweep.
  int wrapColumn(int col) const { return (col % cols_ + cols_) % cols_; }
  /// Points with a return that lost their pixel to a closer point.
  std::size_t collisions() const { return collisions_; }
  std::size_t filledPixels() const;

  void set(int row, int col, std::int32_t point, float range);

 private:
  std::size_t offset(int row, int col) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(col);
  }
  int rows_ = 0;
  int cols_ = 0;
  std::vector<std::int32_t> index_;
  std::vector<float> range_;
  std::size_t collisions_ = 0;
};

}  // namespace dynalabel
