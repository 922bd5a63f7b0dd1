#include "core/io/label_folder.hpp"

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/io/kitti_files.hpp"
#include "core/io/semantic_kitti.hpp"

namespace dynalabel::io {
namespace fs = std::filesystem;

LabelFolder::LabelFolder(const fs::path& dir)
    : dir_(fs::is_directory(dir / "labels") ? dir / "labels" : dir) {}

fs::path LabelFolder::file(std::size_t scan) const {
  return dir_ / (SemanticKittiWriter::scanName(scan) + ".label");
}

bool LabelFolder::has(std::size_t scan) const {
  return fs::exists(file(scan));
}

Labels LabelFolder::read(std::size_t scan, std::size_t points) const {
  const fs::path p = file(scan);
  if (!fs::exists(p))
    failInFile(p.string(), "missing: no predicted labels for scan " + std::to_string(scan));
  const auto bytes = readBinaryFile(p);
  return parseLabelFile(bytes.data(), bytes.size(), p.string(), points);
}

void LabelFolder::write(std::size_t scan, const Labels& labels) const {
  fs::create_directories(dir_);
  writeFileAtomically(file(scan), labels.data(), labels.size() * sizeof(Label));
}

}  // namespace dynalabel::io
