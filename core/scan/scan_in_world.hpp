#pragma once
// One scan as every consumer needs it (the labeller, the GUI's views): read, deskewed with the
// sequence's poses, projected to its range image and placed in a world frame shifted by an
// offset (small coordinates even for georeferenced poses).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/scan/range_image.hpp"
#include "core/scan/scan.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel {

struct ScanInWorld {
  Scan scan;  ///< deskewed when asked, sensor frame at its stamp
  RangeImage image;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  ///< sensor position, world minus offset
  std::vector<Eigen::Vector3f> points;               ///< world minus offset, per point
};

/// Reads scan `index`. With `deskew`, throws Error naming the scan when the sequence's poses do
/// not cover its sweep.
ScanInWorld readScanInWorld(const Sequence& sequence, std::size_t index,
                            const Eigen::Vector3d& offset, bool deskew);

}  // namespace dynalabel
