#include "io/png_format.hpp"

namespace artseg::io {

int PngInfo::channels() const {
  switch (colour_type) {
    case png_format::kTruecolour: return 3;
    case png_format::kGreyscaleAlpha: return 2;
    case png_format::kTruecolourAlpha: return 4;
    default: return 1;
  }
}

size_t PngInfo::bytes_per_pixel() const {
  const size_t bits = static_cast<size_t>(channels()) * static_cast<size_t>(bit_depth);
  return bits < 8 ? 1 : bits / 8;
}

size_t PngInfo::row_bytes() const {
  const uint64_t bits = uint64_t{width} * static_cast<uint64_t>(channels()) * static_cast<uint64_t>(bit_depth);
  return static_cast<size_t>((bits + 7) / 8);
}

bool PngInfo::supported() const {
  if (interlaced) return false;
  if (colour_type == png_format::kGreyscale) return bit_depth == 8 || bit_depth == 16;
  return (colour_type == png_format::kTruecolour || colour_type == png_format::kTruecolourAlpha) && bit_depth == 8;
}

}  // namespace artseg::io
