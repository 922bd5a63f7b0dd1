#include "core/common/text_parse.hpp"

#include <charconv>
#include <cmath>

namespace dynalabel {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::optional<double> parseDouble(std::string_view field) {
  field = trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseInt64(std::string_view field) {
  field = trim(field);
  if (field.empty()) return std::nullopt;
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parseDoubles(std::string_view line, char separator) {
  std::vector<double> values;
  std::size_t i = 0;
  const auto is_sep = [&](char c) {
    return separator == ' ' ? (c == ' ' || c == '\t' || c == '\r') : c == separator;
  };
  while (i < line.size()) {
    if (separator == ' ') {
      while (i < line.size() && is_sep(line[i])) ++i;
      if (i >= line.size()) break;
    }
    std::size_t j = i;
    while (j < line.size() && !is_sep(line[j])) ++j;
    const auto v = parseDouble(line.substr(i, j - i));
    if (!v) return std::nullopt;
    values.push_back(*v);
    i = j + 1;
    if (separator != ' ' && j == line.size()) break;
  }
  return values;
}

}  // namespace dynalabel
