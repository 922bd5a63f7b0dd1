#include "core/store/label_codec.hpp"

#include <cstring>
#include <memory>

#include <zstd.h>

#include "core/common/error.hpp"

namespace dynalabel::store {
namespace {

constexpr std::uint8_t kLabelsV1 = 1;   // run-length (value, length) pairs, zstd
constexpr std::uint8_t kChangesV1 = 1;  // (index, before, after) triples, zstd
constexpr int kLevel = 3;

std::vector<std::uint8_t> compress(std::uint8_t tag, const void* raw, std::size_t size) {
  std::vector<std::uint8_t> out(1 + 8 + ZSTD_compressBound(size));
  out[0] = tag;
  const std::uint64_t n = size;
  std::memcpy(out.data() + 1, &n, 8);
  // A content checksum, so a damaged blob is an error instead of wrong labels.
  thread_local std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> cctx(ZSTD_createCCtx(),
                                                                         &ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, kLevel);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);
  const std::size_t written = ZSTD_compress2(cctx.get(), out.data() + 9, out.size() - 9, raw, size);
  if (ZSTD_isError(written))
    fail(std::string("label compression failed: ") + ZSTD_getErrorName(written));
  out.resize(9 + written);
  return out;
}

std::vector<std::uint8_t> decompress(std::uint8_t tag, const std::vector<std::uint8_t>& data,
                                     const std::string& what) {
  if (data.size() < 9 || data[0] != tag) fail(what + ": unknown or damaged label encoding");
  std::uint64_t n = 0;
  std::memcpy(&n, data.data() + 1, 8);
  if (n > (1ull << 32)) fail(what + ": damaged label data (size " + std::to_string(n) + ")");
  std::vector<std::uint8_t> raw(n);
  const std::size_t got = ZSTD_decompress(raw.data(), raw.size(), data.data() + 9, data.size() - 9);
  if (ZSTD_isError(got) || got != n) fail(what + ": damaged label data");
  return raw;
}

}  // namespace

std::vector<std::uint8_t> encodeLabels(const Labels& labels) {
  std::vector<std::uint32_t> runs;
  for (std::size_t i = 0; i < labels.size();) {
    std::size_t j = i + 1;
    while (j < labels.size() && labels[j] == labels[i]) ++j;
    runs.push_back(labels[i]);
    runs.push_back(static_cast<std::uint32_t>(j - i));
    i = j;
  }
  return compress(kLabelsV1, runs.data(), runs.size() * 4);
}

Labels decodeLabels(const std::vector<std::uint8_t>& data, const std::string& what) {
  const auto raw = decompress(kLabelsV1, data, what);
  if (raw.size() % 8 != 0) fail(what + ": damaged label data");
  Labels labels;
  for (std::size_t k = 0; k < raw.size(); k += 8) {
    std::uint32_t value, length;
    std::memcpy(&value, raw.data() + k, 4);
    std::memcpy(&length, raw.data() + k + 4, 4);
    if (labels.size() + length > (1u << 28)) fail(what + ": damaged label data");
    labels.insert(labels.end(), length, value);
  }
  return labels;
}

std::vector<std::uint8_t> encodeChanges(const std::vector<PointChange>& changes) {
  std::vector<std::uint32_t> raw;
  raw.reserve(changes.size() * 3);
  for (const auto& c : changes) {
    raw.push_back(c.index);
    raw.push_back(c.before);
    raw.push_back(c.after);
  }
  return compress(kChangesV1, raw.data(), raw.size() * 4);
}

std::vector<PointChange> decodeChanges(const std::vector<std::uint8_t>& data,
                                       const std::string& what) {
  const auto raw = decompress(kChangesV1, data, what);
  if (raw.size() % 12 != 0) fail(what + ": damaged edit data");
  std::vector<PointChange> out(raw.size() / 12);
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::memcpy(&out[k].index, raw.data() + 12 * k, 4);
    std::memcpy(&out[k].before, raw.data() + 12 * k + 4, 4);
    std::memcpy(&out[k].after, raw.data() + 12 * k + 8, 4);
  }
  return out;
}

}  // namespace dynalabel::store
