#include "io/png_encode.hpp"

#include <algorithm>

#include "io/crc32.hpp"
#include "io/png_filter.hpp"
#include "io/png_format.hpp"
#include "io/zlib_stream.hpp"

namespace artseg::io {
namespace {

namespace pf = png_format;

constexpr size_t kIdatChunkBytes = size_t{1} << 20;
constexpr size_t kMaxKeptBytes = size_t{8} << 20;  // a larger row buffer is released after its image

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

void put_chunk(std::vector<uint8_t>& out, uint32_t type, const uint8_t* data, size_t length) {
  put_be32(out, static_cast<uint32_t>(length));
  const size_t start = out.size();
  put_be32(out, type);
  out.insert(out.end(), data, data + length);
  put_be32(out, crc32(0, out.data() + start, length + 4));
}

// The PNG of rows in PNG byte order (`row_bytes` each, big-endian 16-bit samples).
std::vector<uint8_t> encode(const uint8_t* rows, const PngInfo& info) {
  const size_t row_bytes = info.row_bytes();
  const size_t bpp = info.bytes_per_pixel();
  // Kept per thread (every byte is rewritten): no fresh pages per image.
  thread_local std::vector<uint8_t> filtered;
  filtered.resize((row_bytes + 1) * info.height);
  const std::vector<uint8_t> zeros(row_bytes, 0);
  const uint8_t* prior = zeros.data();
  for (size_t v = 0; v < info.height; ++v) {
    const uint8_t* row = rows + v * row_bytes;
    uint8_t* out = filtered.data() + v * (row_bytes + 1);
    out[0] = choose_filter(row, prior, row_bytes, bpp, out + 1);
    prior = row;
  }
  const std::vector<uint8_t> compressed = zlib_compress(filtered.data(), filtered.size());
  if (filtered.capacity() > kMaxKeptBytes) std::vector<uint8_t>().swap(filtered);

  std::vector<uint8_t> file(pf::kSignature.begin(), pf::kSignature.end());
  file.reserve(compressed.size() + 64);
  std::vector<uint8_t> ihdr;
  put_be32(ihdr, info.width);
  put_be32(ihdr, info.height);
  ihdr.push_back(static_cast<uint8_t>(info.bit_depth));
  ihdr.push_back(static_cast<uint8_t>(info.colour_type));
  ihdr.push_back(0);  // compression: deflate
  ihdr.push_back(0);  // filter method 0
  ihdr.push_back(0);  // not interlaced
  put_chunk(file, pf::kIhdr, ihdr.data(), ihdr.size());
  for (size_t at = 0; at < compressed.size(); at += kIdatChunkBytes) {
    put_chunk(file, pf::kIdat, compressed.data() + at, std::min(kIdatChunkBytes, compressed.size() - at));
  }
  put_chunk(file, pf::kIend, nullptr, 0);
  return file;
}

}  // namespace

std::vector<uint8_t> encode_png8(const uint8_t* samples, uint32_t width, uint32_t height, int channels) {
  PngInfo info;
  info.width = width;
  info.height = height;
  info.bit_depth = 8;
  info.colour_type = channels == 3 ? pf::kTruecolour : pf::kGreyscale;
  return encode(samples, info);
}

std::vector<uint8_t> encode_png16(const uint16_t* samples, uint32_t width, uint32_t height) {
  PngInfo info;
  info.width = width;
  info.height = height;
  info.bit_depth = 16;
  info.colour_type = pf::kGreyscale;
  const size_t count = size_t{width} * height;
  std::vector<uint8_t> rows(2 * count);
  for (size_t i = 0; i < count; ++i) {
    rows[2 * i] = static_cast<uint8_t>(samples[i] >> 8);
    rows[2 * i + 1] = static_cast<uint8_t>(samples[i] & 0xFFu);
  }
  return encode(rows.data(), info);
}

}  // namespace artseg::io
