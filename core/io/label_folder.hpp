#pragma once
// A folder of predicted labels, one SemanticKITTI .label file per scan named by scan index
// (000000.label, ...), either directly in the folder or in its labels/ subfolder.
#include <filesystem>
#include <optional>

#include "core/scan/labels.hpp"

namespace dynalabel::io {

class LabelFolder {
 public:
  explicit LabelFolder(const std::filesystem::path& dir);
  bool has(std::size_t scan) const;
  /// Labels of `scan`, checked against the scan's point count.
  Labels read(std::size_t scan, std::size_t points) const;
  void write(std::size_t scan, const Labels& labels) const;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path file(std::size_t scan) const;
  std::filesystem::path dir_;
};

}  // namespace dynalabel::io
