#pragma once
// Locale-independent number parsing for the text formats (poses, calib, times, CSV).
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace dynalabel {

/// Splits on spaces/tabs (or `separator` when given) and parses each field as a double.
/// Returns nullopt if any field is not a finite number.
std::optional<std::vector<double>> parseDoubles(std::string_view line, char separator = ' ');

std::optional<double> parseDouble(std::string_view field);
std::optional<std::int64_t> parseInt64(std::string_view field);

std::string_view trim(std::string_view s);

}  // namespace dynalabel
