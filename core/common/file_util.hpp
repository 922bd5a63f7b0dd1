#pragma once
// Whole-file reads and crash-safe writes (write to a temporary file, then rename).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dynalabel {

std::vector<std::uint8_t> readBinaryFile(const std::filesystem::path& path);
std::string readTextFile(const std::filesystem::path& path);

/// Writes `size` bytes so that `path` holds either its old content or the new one, never a mix.
void writeFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size);
void writeFileAtomically(const std::filesystem::path& path, std::string_view text);

/// Splits text into lines (without the line ends; a trailing empty line is dropped).
std::vector<std::string_view> splitLines(std::string_view text);

}  // namespace dynalabel
