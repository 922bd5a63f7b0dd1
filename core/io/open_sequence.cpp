#include <filesystem>

#include "core/common/error.hpp"
#include "core/io/pcd_directory.hpp"
#include "core/io/rosbag/doals_bag.hpp"
#include "core/io/semantic_kitti.hpp"
#include "core/scan/sequence.hpp"

namespace dynalabel {

std::unique_ptr<Sequence> openSequence(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (!fs::exists(p)) fail(path + ": no such file or folder");
  if (io::looksLikeBag(p)) return io::openDoalsBag(p);
  if (io::looksLikeSemanticKitti(p)) return io::openSemanticKitti(p);
  if (io::looksLikePcdDirectory(p)) return io::openPcdDirectory(p);
  fail(path +
       ": not a supported sequence (a SemanticKITTI sequence folder, a folder of .pcd "
       "files or a DOALS .bag file)");
}

}  // namespace dynalabel
