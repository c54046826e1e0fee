// Helpers of the PNG codec tests: PNG files assembled chunk by chunk (any IHDR,
// any image data, rows filtered with a chosen type), hand-made DEFLATE bit
// streams, and OpenCV as the oracle reader/writer.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/adler32.hpp"
#include "io/crc32.hpp"
#include "io/png_filter.hpp"
#include "io/png_format.hpp"
#include "io/zlib_stream.hpp"
#include "support/random.hpp"

namespace artseg::test {

using Bytes = std::vector<uint8_t>;

inline void put_be32(Bytes& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(v >> shift));
}

inline void put_chunk(Bytes& out, const char* type, const Bytes& data) {
  put_be32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(type[k]));
  out.insert(out.end(), data.begin(), data.end());
  put_be32(out, io::crc32(0, out.data() + start, data.size() + 4));
}

inline Bytes ihdr(uint32_t width, uint32_t height, int bit_depth, int colour_type, int interlace = 0) {
  Bytes h;
  put_be32(h, width);
  put_be32(h, height);
  h.push_back(static_cast<uint8_t>(bit_depth));
  h.push_back(static_cast<uint8_t>(colour_type));
  h.push_back(0);
  h.push_back(0);
  h.push_back(static_cast<uint8_t>(interlace));
  return h;
}

// A PNG of the given IHDR and zlib stream (one IDAT per `idat_chunk` bytes).
inline Bytes png_file(const Bytes& header, const Bytes& zlib, size_t idat_chunk = 1u << 20) {
  Bytes file(io::png_format::kSignature.begin(), io::png_format::kSignature.end());
  put_chunk(file, "IHDR", header);
  for (size_t at = 0; at < zlib.size(); at += idat_chunk) {
    put_chunk(file, "IDAT", Bytes(zlib.begin() + static_cast<std::ptrdiff_t>(at),
                                  zlib.begin() + static_cast<std::ptrdiff_t>(std::min(zlib.size(), at + idat_chunk))));
  }
  put_chunk(file, "IEND", {});
  return file;
}

// A PNG of rows (PNG byte order) with row v filtered by types[v % types.size()].
inline Bytes png_with_filters(const Bytes& rows, uint32_t width, uint32_t height, int bit_depth, int colour_type,
                              const std::vector<uint8_t>& types, size_t idat_chunk = 1u << 20) {
  io::PngInfo info;
  info.width = width;
  info.height = height;
  info.bit_depth = bit_depth;
  info.colour_type = colour_type;
  const size_t n = info.row_bytes();
  Bytes raw;
  const Bytes zeros(n, 0);
  Bytes filtered(n);
  for (size_t v = 0; v < height; ++v) {
    const uint8_t type = types[v % types.size()];
    const uint8_t* prior = v == 0 ? zeros.data() : rows.data() + (v - 1) * n;
    io::filter_row(type, rows.data() + v * n, prior, n, info.bytes_per_pixel(), filtered.data());
    raw.push_back(type);
    raw.insert(raw.end(), filtered.begin(), filtered.end());
  }
  return png_file(ihdr(width, height, bit_depth, colour_type), io::zlib_compress(raw.data(), raw.size()), idat_chunk);
}

// Random bytes with some structure (runs and repeats), so that every filter and
// match kind occurs.
inline Bytes structured_bytes(std::mt19937_64& rng, size_t size) {
  Bytes b;
  UniformInt<int> byte(0, 255), kind(0, 3), run(1, 40);
  while (b.size() < size) {
    const int k = kind(rng);
    const size_t n = static_cast<size_t>(run(rng));
    if (k == 0) {
      for (size_t i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(byte(rng)));
    } else if (k == 1) {
      b.insert(b.end(), n, static_cast<uint8_t>(byte(rng)));
    } else if (k == 2 && b.size() > n) {
      const size_t from = b.size() - n - static_cast<size_t>(UniformInt<int>(0, static_cast<int>(b.size() - n))(rng));
      for (size_t i = 0; i < n; ++i) b.push_back(b[from + i]);
    } else {
      const uint8_t base = static_cast<uint8_t>(byte(rng));
      for (size_t i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(base + i));
    }
  }
  b.resize(size);
  return b;
}

// OpenCV's decoding of a PNG in memory (IMREAD_UNCHANGED).
inline cv::Mat opencv_decode(const Bytes& file) {
  const cv::Mat encoded(1, static_cast<int>(file.size()), CV_8UC1, const_cast<uint8_t*>(file.data()));
  return cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
}

// The samples of an OpenCV image in PNG channel order (RGB, RGBA), row-major.
inline Bytes mat_bytes_png_order(const cv::Mat& m) {
  Bytes out;
  for (int v = 0; v < m.rows; ++v) {
    const uint8_t* row = m.ptr<uint8_t>(v);
    const size_t ch = static_cast<size_t>(m.channels());
    for (int u = 0; u < m.cols; ++u) {
      const uint8_t* px = row + static_cast<size_t>(u) * ch;
      if (ch >= 3) {
        out.push_back(px[2]);
        out.push_back(px[1]);
        out.push_back(px[0]);
        if (ch == 4) out.push_back(px[3]);
      } else {
        out.insert(out.end(), px, px + ch);
      }
    }
  }
  return out;
}

// LSB-first bit writer for hand-made DEFLATE streams.
class TestBitWriter {
 public:
  void put(uint32_t v, unsigned n) {
    for (unsigned k = 0; k < n; ++k) {
      if (count_ % 8 == 0) bytes_.push_back(0);
      bytes_.back() = static_cast<uint8_t>(bytes_.back() | (((v >> k) & 1u) << (count_ % 8)));
      ++count_;
    }
  }
  // A Huffman code of `len` bits, first bit most significant (RFC 1951 3.1.1).
  void put_code(uint32_t code, unsigned len) {
    for (unsigned k = len; k > 0; --k) put((code >> (k - 1)) & 1u, 1);
  }
  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
  size_t count_ = 0;
};

// A zlib stream around raw DEFLATE data (the Adler-32 of `expected`, the data it should decode to).
inline Bytes zlib_wrap(const Bytes& deflate, const Bytes& expected) {
  Bytes z{0x78, 0x01};
  z.insert(z.end(), deflate.begin(), deflate.end());
  put_be32(z, io::adler32(1, expected.data(), expected.size()));
  return z;
}

}  // namespace artseg::test
