#include "sim/recording/import/decompression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <array>
#include <memory>

#include "sim/core/error.h"

namespace millimap {
namespace {

constexpr size_t kStep = 1 << 16;  // output grows by this much when the size is unknown

Decompressed Zstd(const char* data, size_t size, uint64_t expected, const std::string& where,
                  bool allow_partial) {
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
  Decompressed out;
  out.bytes.resize(expected > 0 ? expected + 1 : kStep);  // one spare byte reveals overflow
  ZSTD_inBuffer in{data, size, 0};
  size_t produced = 0;
  size_t last = 1;
  while (in.pos < in.size || last != 0) {
    if (produced == out.bytes.size()) {
      RequireInput(expected == 0, where,
                   "zstd data decompresses to more than the declared " +
                       std::to_string(expected) + " bytes");
      out.bytes.resize(out.bytes.size() + kStep);
    }
    ZSTD_outBuffer o{out.bytes.data() + produced, out.bytes.size() - produced, 0};
    last = ZSTD_decompressStream(ctx.get(), &o, &in);
    if (ZSTD_isError(last)) {
      ThrowInputError(where, std::string("zstd: ") + ZSTD_getErrorName(last));
    }
    produced += o.pos;
    if (in.pos == in.size && o.pos == 0 && last != 0) break;  // input ended mid-frame
  }
  out.bytes.resize(produced);
  out.complete = last == 0 && in.pos == in.size;
  if (!out.complete && !allow_partial) {
    ThrowInputError(where, "zstd data ends before its frame does (truncated?)");
  }
  return out;
}

Decompressed Lz4(const char* data, size_t size, uint64_t expected, const std::string& where,
                 bool allow_partial) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    throw std::runtime_error("cannot create an LZ4 decompression context");
  }
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
      raw, LZ4F_freeDecompressionContext);
  Decompressed out;
  out.bytes.resize(expected > 0 ? expected + 1 : kStep);  // one spare byte reveals overflow
  size_t consumed = 0, produced = 0, hint = 1;
  while (consumed < size && hint != 0) {
    if (produced == out.bytes.size()) {
      RequireInput(expected == 0, where,
                   "lz4 data decompresses to more than the declared " +
                       std::to_string(expected) + " bytes");
      out.bytes.resize(out.bytes.size() + kStep);
    }
    size_t dst = out.bytes.size() - produced;
    size_t src = size - consumed;
    hint = LZ4F_decompress(ctx.get(), out.bytes.data() + produced, &dst, data + consumed, &src,
                           nullptr);
    if (LZ4F_isError(hint)) ThrowInputError(where, std::string("lz4: ") + LZ4F_getErrorName(hint));
    consumed += src;
    produced += dst;
    if (src == 0 && dst == 0) break;
  }
  out.bytes.resize(produced);
  out.complete = hint == 0;
  if (!out.complete && !allow_partial) {
    ThrowInputError(where, "lz4 data ends before its frame does (truncated?)");
  }
  return out;
}

}  // namespace

Decompressed Decompress(const std::string& compression, const char* data, size_t size,
                        uint64_t expected_size, const std::string& where, bool allow_partial) {
  Decompressed out;
  if (compression.empty()) {
    out.bytes.assign(data, size);
  } else if (compression == "zstd") {
    out = Zstd(data, size, expected_size, where, allow_partial);
  } else if (compression == "lz4") {
    out = Lz4(data, size, expected_size, where, allow_partial);
  } else {
    ThrowInputError(where,
                    "compression '" + compression + "', expected '' (none), 'zstd' or 'lz4'");
  }
  if (out.complete && expected_size > 0 && out.bytes.size() != expected_size) {
    ThrowInputError(where, "decompressed to " + std::to_string(out.bytes.size()) +
                               " bytes, the record declares " + std::to_string(expected_size));
  }
  return out;
}

uint32_t Crc32(const char* data, size_t size) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    crc = table[(crc ^ static_cast<unsigned char>(data[i])) & 0xFF] ^ (crc >> 8);
  }
  return crc ^ 0xFFFFFFFFu;
}

}  // namespace millimap
