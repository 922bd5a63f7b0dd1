#pragma once
// A sequence stored as a folder of PCD files (one per scan, sorted by name) with a poses file:
// poses.txt in KITTI format (one pose per scan) or TUM format (stamped, interpolated), or
// trajectory.tum. Stamps come from times.txt, or from the file names when they are times
// (integer nanoseconds or decimal seconds). Labels come from a "label" field in the PCD files.
#include <filesystem>
#include <memory>

#include "core/scan/sequence.hpp"

namespace dynalabel::io {

bool looksLikePcdDirectory(const std::filesystem::path& path);
std::unique_ptr<Sequence> openPcdDirectory(const std::filesystem::path& path);

}  // namespace dynalabel::io
