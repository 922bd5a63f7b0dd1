#include "core/io/doals_indices.hpp"

#include <sstream>

#include "core/common/error.hpp"
#include "core/common/file_util.hpp"
#include "core/common/text_parse.hpp"
#include "core/scan/scan.hpp"

namespace dynalabel::io {

DoalsIndices parseDoalsIndices(std::string_view text, const std::string& name) {
  DoalsIndices out;
  const auto lines = splitLines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string_view line = trim(lines[k]);
    if (line.empty() || line.front() == '#') continue;
    std::size_t pos = 0;
    std::vector<std::int64_t> values;
    while (pos <= line.size()) {
      std::size_t end = line.find(',', pos);
      if (end == std::string_view::npos) end = line.size();
      const std::string_view field = trim(line.substr(pos, end - pos));
      if (!field.empty()) {
        const auto v = parseInt64(field);
        if (!v || *v < 0)
          failAtLine(
              name, k + 1,
              "expected a non-negative integer, got '" + std::string(field.substr(0, 30)) + "'");
        values.push_back(*v);
      } else if (end != line.size()) {
        failAtLine(name, k + 1, "empty field");
      }
      pos = end + 1;
    }
    if (values.empty()) continue;
    const std::int64_t stamp = values.front();
    if (out.count(stamp))
      failAtLine(name, k + 1, "stamp " + std::to_string(stamp) + " appears twice");
    std::vector<std::uint32_t> indices;
    indices.reserve(values.size() - 1);
    for (std::size_t j = 1; j < values.size(); ++j) {
      if (values[j] > 0xFFFFFFFFLL) failAtLine(name, k + 1, "point index too large");
      indices.push_back(static_cast<std::uint32_t>(values[j]));
    }
    out.emplace(stamp, std::move(indices));
  }
  return out;
}

std::string formatDoalsIndices(const DoalsIndices& indices) {
  std::ostringstream out;
  for (const auto& [stamp, list] : indices) {
    out << stamp;
    for (auto i : list) out << ',' << i;
    out << '\n';
  }
  return out.str();
}

Labels labelsFromIndices(const std::vector<std::uint32_t>& dynamic, const Scan& scan,
                         const std::string& where) {
  Labels labels(scan.size(), label::make(label::kUnlabeled));
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.hasReturn(i)) labels[i] = label::make(label::kStatic);
  for (auto i : dynamic) {
    if (i >= scan.size())
      failInFile(where, "dynamic point index " + std::to_string(i) + " outside a scan of " +
                            std::to_string(scan.size()) + " points");
    labels[i] = label::make(label::kMoving);
  }
  return labels;
}

std::vector<std::uint32_t> indicesFromLabels(const Labels& labels) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (label::isMoving(labels[i])) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

}  // namespace dynalabel::io
