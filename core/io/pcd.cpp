#include "core/io/pcd.hpp"

#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/text_parse.hpp"

namespace dynalabel::io {
namespace {

struct Header {
  std::vector<std::string> names;
  std::vector<std::size_t> sizes;
  std::vector<char> types;
  std::vector<std::size_t> counts;
  std::size_t width = 0, height = 1, points = 0;
  std::string data;
  std::size_t data_offset = 0;
  std::size_t data_line = 0;
};

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

std::size_t parseCount(std::string_view w, const std::string& name, std::size_t line) {
  const auto v = parseInt64(w);
  if (!v || *v < 0 || *v > (1LL << 32))
    failAtLine(name, line, "invalid number '" + std::string(w) + "'");
  return static_cast<std::size_t>(*v);
}

Header parseHeader(const std::uint8_t* data, std::size_t size, const std::string& name) {
  Header h;
  std::size_t pos = 0, line_no = 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  while (pos < size) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = size;
    const std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;
    const auto w = words(line);
    if (w.empty() || w[0].front() == '#') continue;
    const std::string_view key = w[0];
    auto rest = std::vector<std::string_view>(w.begin() + 1, w.end());
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS")
      for (auto f : rest) h.names.emplace_back(f);
    else if (key == "SIZE")
      for (auto f : rest) h.sizes.push_back(parseCount(f, name, line_no));
    else if (key == "TYPE")
      for (auto f : rest) h.types.push_back(f.empty() ? '?' : f[0]);
    else if (key == "COUNT")
      for (auto f : rest) h.counts.push_back(parseCount(f, name, line_no));
    else if (key == "WIDTH" && rest.size() == 1)
      h.width = parseCount(rest[0], name, line_no);
    else if (key == "HEIGHT" && rest.size() == 1)
      h.height = parseCount(rest[0], name, line_no);
    else if (key == "POINTS" && rest.size() == 1)
      h.points = parseCount(rest[0], name, line_no);
    else if (key == "DATA" && rest.size() == 1) {
      h.data = std::string(rest[0]);
      h.data_offset = std::min(pos, size);
      h.data_line = line_no;
      break;
    } else {
      failAtLine(name, line_no, "unexpected header line '" + std::string(line.substr(0, 40)) + "'");
    }
  }
  if (h.data.empty()) failInFile(name, "no DATA line: not a PCD file or truncated header");
  if (h.names.empty()) failInFile(name, "no FIELDS line");
  if (h.counts.empty()) h.counts.assign(h.names.size(), 1);
  if (h.sizes.size() != h.names.size() || h.types.size() != h.names.size() ||
      h.counts.size() != h.names.size())
    failInFile(name, "FIELDS, SIZE, TYPE and COUNT must have the same length");
  if (h.points == 0) h.points = h.width * h.height;
  if (h.width * h.height != h.points)
    failInFile(name, "WIDTH x HEIGHT (" + std::to_string(h.width * h.height) + ") != POINTS (" +
                         std::to_string(h.points) + ")");
  return h;
}

ScalarType scalarTypeOf(char type, std::size_t size, const std::string& field,
                        const std::string& name) {
  if (type == 'F' && size == 4) return ScalarType::F32;
  if (type == 'F' && size == 8) return ScalarType::F64;
  if (type == 'U' && size == 1) return ScalarType::U8;
  if (type == 'U' && size == 2) return ScalarType::U16;
  if (type == 'U' && size == 4) return ScalarType::U32;
  if (type == 'I' && size == 1) return ScalarType::I8;
  if (type == 'I' && size == 2) return ScalarType::I16;
  if (type == 'I' && size == 4) return ScalarType::I32;
  failInFile(name, "field '" + field + "' has unsupported TYPE " + std::string(1, type) +
                       " with SIZE " + std::to_string(size));
}

PointLayout layoutOf(const Header& h, const std::string& name) {
  PointLayout layout;
  for (std::size_t k = 0; k < h.names.size(); ++k) {
    if (h.counts[k] == 0 || h.counts[k] > 4096) failInFile(name, "invalid COUNT for " + h.names[k]);
    PointField f{h.names[k], layout.stride, scalarTypeOf(h.types[k], h.sizes[k], h.names[k], name),
                 h.counts[k]};
    layout.stride += h.sizes[k] * h.counts[k];
    layout.fields.push_back(f);
  }
  return layout;
}

// LZF decompression as used by PCL's binary_compressed encoding.
std::vector<std::uint8_t> lzfDecompress(const std::uint8_t* in, std::size_t in_size,
                                        std::size_t out_size, const std::string& name) {
  std::vector<std::uint8_t> out(out_size);
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (ip + len > in_size || op + len > out_size) failInFile(name, "corrupt compressed data");
      std::memcpy(out.data() + op, in + ip, len);
      ip += len;
      op += len;
    } else {  // back reference
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_size) failInFile(name, "corrupt compressed data");
        len += in[ip++];
      }
      len += 2;
      if (ip >= in_size) failInFile(name, "corrupt compressed data");
      const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
      if (back > op || op + len > out_size) failInFile(name, "corrupt compressed data");
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];
    }
  }
  if (op != out_size) failInFile(name, "compressed data is shorter than announced");
  return out;
}

void writeScalarFromText(std::uint8_t* dst, ScalarType type, std::string_view word,
                         const std::string& name, std::size_t line) {
  double v;
  if (word == "nan" || word == "NaN" || word == "-nan")
    v = std::numeric_limits<double>::quiet_NaN();
  else if (auto d = parseDouble(word))
    v = *d;
  else
    failAtLine(name, line, "invalid value '" + std::string(word.substr(0, 30)) + "'");
  switch (type) {
    case ScalarType::F32: {
      const float f = static_cast<float>(v);
      std::memcpy(dst, &f, 4);
      break;
    }
    case ScalarType::F64:
      std::memcpy(dst, &v, 8);
      break;
    case ScalarType::U8: {
      const auto x = static_cast<std::uint8_t>(v);
      std::memcpy(dst, &x, 1);
      break;
    }
    case ScalarType::I8: {
      const auto x = static_cast<std::int8_t>(v);
      std::memcpy(dst, &x, 1);
      break;
    }
    case ScalarType::U16: {
      const auto x = static_cast<std::uint16_t>(v);
      std::memcpy(dst, &x, 2);
      break;
    }
    case ScalarType::I16: {
      const auto x = static_cast<std::int16_t>(v);
      std::memcpy(dst, &x, 2);
      break;
    }
    case ScalarType::U32: {
      const auto x = static_cast<std::uint32_t>(v);
      std::memcpy(dst, &x, 4);
      break;
    }
    case ScalarType::I32: {
      const auto x = static_cast<std::int32_t>(v);
      std::memcpy(dst, &x, 4);
      break;
    }
  }
}

}  // namespace

PcdCloud parsePcd(const std::uint8_t* data, std::size_t size, const std::string& name,
                  std::int64_t stamp_ns) {
  const Header h = parseHeader(data, size, name);
  const PointLayout layout = layoutOf(h, name);
  const std::uint8_t* body = data + h.data_offset;
  const std::size_t body_size = size - h.data_offset;
  std::vector<std::uint8_t> records;
  if (h.data == "binary") {
    if (layout.stride != 0 && body_size / layout.stride < h.points)
      failAtOffset(name, size,
                   "truncated: " + std::to_string(h.points) + " points announced, " +
                       std::to_string(body_size / layout.stride) + " present");
    records.assign(body, body + h.points * layout.stride);
  } else if (h.data == "binary_compressed") {
    if (body_size < 8) failAtOffset(name, size, "truncated compressed header");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, body, 4);
    std::memcpy(&uncompressed, body + 4, 4);
    if (compressed > body_size - 8) failAtOffset(name, size, "truncated compressed data");
    if (uncompressed != h.points * layout.stride)
      failInFile(name, "compressed size does not match POINTS x record size");
    // LZF expands at most ~88:1 (its longest back reference, 264 bytes, costs 3 bytes).
    if (uncompressed > std::size_t{compressed} * 100 + 1024)
      failInFile(name, "corrupt compressed data (implausible expansion)");
    const auto soa = lzfDecompress(body + 8, compressed, uncompressed, name);
    // Compressed PCD stores each field for all points in turn; interleave into records.
    records.resize(uncompressed);
    std::size_t field_start = 0;
    for (const auto& f : layout.fields) {
      const std::size_t bytes = scalarSize(f.type) * f.count;
      for (std::size_t i = 0; i < h.points; ++i)
        std::memcpy(records.data() + i * layout.stride + f.offset,
                    soa.data() + field_start + i * bytes, bytes);
      field_start += bytes * h.points;
    }
  } else if (h.data == "ascii") {
    // Every point needs at least one character per value: more points than bytes is truncation.
    if (h.points > body_size)
      failAtOffset(name, size, "truncated: " + std::to_string(h.points) + " points announced");
    records.resize(h.points * layout.stride);
    const std::string_view text(reinterpret_cast<const char*>(body), body_size);
    std::size_t pos = 0, point = 0, line_no = h.data_line;
    while (point < h.points && pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      const auto w = words(text.substr(pos, end - pos));
      ++line_no;
      pos = end + 1;
      if (w.empty()) continue;
      std::size_t k = 0;
      for (const auto& f : layout.fields) {
        for (std::size_t c = 0; c < f.count; ++c, ++k) {
          if (k >= w.size()) failAtLine(name, line_no, "too few values on the line");
          writeScalarFromText(
              records.data() + point * layout.stride + f.offset + c * scalarSize(f.type), f.type,
              w[k], name, line_no);
        }
      }
      ++point;
    }
    if (point < h.points)
      failAtLine(name, line_no,
                 "truncated: " + std::to_string(h.points) + " points announced, " +
                     std::to_string(point) + " present");
  } else {
    failInFile(name, "unsupported DATA encoding '" + h.data + "'");
  }
  PcdCloud cloud;
  cloud.width = h.width;
  cloud.height = h.height;
  cloud.points = decodePoints(records.data(), h.points, layout, stamp_ns, name);
  return cloud;
}

std::vector<std::uint8_t> encodePcd(const Scan& scan, const Labels* labels, PcdEncoding encoding) {
  const bool with_labels = labels && labels->size() == scan.size();
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
         << "FIELDS x y z intensity time ring" << (with_labels ? " label" : "") << "\n"
         << "SIZE 4 4 4 4 4 2" << (with_labels ? " 4" : "") << "\n"
         << "TYPE F F F F F U" << (with_labels ? " U" : "") << "\n"
         << "COUNT 1 1 1 1 1 1" << (with_labels ? " 1" : "") << "\n"
         << "WIDTH " << scan.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
         << "POINTS " << scan.size() << "\nDATA "
         << (encoding == PcdEncoding::Ascii ? "ascii" : "binary") << "\n";
  const std::string head = header.str();
  std::vector<std::uint8_t> out(head.begin(), head.end());
  if (encoding == PcdEncoding::Ascii) {
    std::ostringstream body;
    body << std::setprecision(9);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      body << scan.xyz[i].x() << ' ' << scan.xyz[i].y() << ' ' << scan.xyz[i].z() << ' '
           << scan.intensity[i] << ' ' << scan.time[i] << ' ' << scan.ring[i];
      if (with_labels) body << ' ' << (*labels)[i];
      body << '\n';
    }
    const std::string b = body.str();
    out.insert(out.end(), b.begin(), b.end());
    return out;
  }
  const std::size_t stride = 22 + (with_labels ? 4 : 0);
  const std::size_t start = out.size();
  out.resize(start + stride * scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    std::uint8_t* p = out.data() + start + i * stride;
    std::memcpy(p, scan.xyz[i].data(), 12);
    std::memcpy(p + 12, &scan.intensity[i], 4);
    std::memcpy(p + 16, &scan.time[i], 4);
    std::memcpy(p + 20, &scan.ring[i], 2);
    if (with_labels) std::memcpy(p + 22, &(*labels)[i], 4);
  }
  return out;
}

}  // namespace dynalabel::io
