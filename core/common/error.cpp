#include "core/common/error.hpp"

namespace dynalabel {

void fail(const std::string& what) {
  throw Error(what);
}

void failInFile(const std::string& file, const std::string& what) {
  throw Error(file + ": " + what);
}

void failAtLine(const std::string& file, std::size_t line, const std::string& what) {
  throw Error(file + ":" + std::to_string(line) + ": " + what);
}

void failAtOffset(const std::string& file, std::size_t offset, const std::string& what) {
  throw Error(file + ": at byte " + std::to_string(offset) + ": " + what);
}

}  // namespace dynalabel
