#include "core/common/file_util.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "core/common/error.hpp"

namespace dynalabel {
namespace fs = std::filesystem;

std::vector<std::uint8_t> readBinaryFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) failInFile(path.string(), "cannot open for reading");
  const std::streamsize size = in.tellg();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    failInFile(path.string(), "read failed");
  return bytes;
}

std::string readTextFile(const fs::path& path) {
  const auto bytes = readBinaryFile(path);
  return std::string(bytes.begin(), bytes.end());
}

void writeFileAtomically(const fs::path& path, const void* data, std::size_t size) {
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) failInFile(path.string(), "cannot open for writing");
  const auto* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      ::close(fd);
      ::unlink(tmp.c_str());
      failInFile(path.string(), "write failed (disk full?)");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) failInFile(path.string(), "close failed");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) failInFile(path.string(), "rename failed: " + ec.message());
}

void writeFileAtomically(const fs::path& path, std::string_view text) {
  writeFileAtomically(path, text.data(), text.size());
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

}  // namespace dynalabel
