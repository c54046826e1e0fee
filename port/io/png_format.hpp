// The constants of the PNG format (W3C PNG specification, 3rd edition; RFC 2083)
// that png_decode.cpp and png_encode.cpp share, and the image header (IHDR).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace artseg::io {

namespace png_format {
inline constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
inline constexpr size_t kChunkOverhead = 12;  // length, type, CRC
inline constexpr uint32_t kIhdrLength = 13;
inline constexpr uint32_t kMaxChunkLength = 0x7FFFFFFFu;  // 2^31 - 1 (section 5.3)

// Colour types (section 11.2.2).
inline constexpr int kGreyscale = 0;
inline constexpr int kTruecolour = 2;
inline constexpr int kIndexed = 3;
inline constexpr int kGreyscaleAlpha = 4;
inline constexpr int kTruecolourAlpha = 6;

// Filter types (section 9.2).
inline constexpr uint8_t kFilterNone = 0;
inline constexpr uint8_t kFilterSub = 1;
inline constexpr uint8_t kFilterUp = 2;
inline constexpr uint8_t kFilterAverage = 3;
inline constexpr uint8_t kFilterPaeth = 4;
inline constexpr int kFilterTypes = 5;

// What this reader accepts (bounded sizes: no overflow, no huge allocation):
// width and height each, and the pixel count.
inline constexpr uint32_t kMaxDimension = 1u << 16;
inline constexpr uint64_t kMaxPixels = uint64_t{1} << 26;

// DEFLATE's densest coding: 258 bytes from a 1-bit length code and a 1-bit distance
// code, 1032 bytes per compressed byte. A longer image cannot come from its IDAT data.
inline constexpr uint64_t kMaxInflateRatio = 1032;

constexpr uint32_t chunk_type(char a, char b, char c, char d) {
  return static_cast<uint32_t>(static_cast<uint8_t>(a)) << 24 | static_cast<uint32_t>(static_cast<uint8_t>(b)) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(c)) << 8 | static_cast<uint32_t>(static_cast<uint8_t>(d));
}
inline constexpr uint32_t kIhdr = chunk_type('I', 'H', 'D', 'R');
inline constexpr uint32_t kIdat = chunk_type('I', 'D', 'A', 'T');
inline constexpr uint32_t kIend = chunk_type('I', 'E', 'N', 'D');
inline constexpr uint32_t kPlte = chunk_type('P', 'L', 'T', 'E');
// A chunk whose type's first letter is upper case is critical (section 5.4).
constexpr bool is_critical(uint32_t type) { return (type & 0x20000000u) == 0; }
}  // namespace png_format

// The image header (IHDR), checked against the specification's allowed combinations.
struct PngInfo {
  uint32_t width = 0;
  uint32_t height = 0;
  int bit_depth = 0;   // bits per sample
  int colour_type = 0;  // png_format::kGreyscale ...
  bool interlaced = false;

  int channels() const;          // samples per pixel (1 for indexed colour)
  size_t bytes_per_pixel() const;  // the filters' byte distance: at least 1
  size_t row_bytes() const;      // bytes of one unfiltered row
  // Whether png_decode.hpp decodes it: non-interlaced 8/16-bit greyscale, 8-bit RGB / RGBA.
  bool supported() const;
};

}  // namespace artseg::io
