// A PNG reader (W3C PNG specification; RFC 2083): the signature, IHDR, IDAT and
// IEND with every chunk's CRC checked, zlib-compressed image data
// (zlib_stream.hpp), all five filter types; non-interlaced 8/16-bit greyscale
// and 8-bit RGB / RGBA (the kinds of the recording format). Ancillary chunks
// are skipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/png_format.hpp"

namespace artseg::io {

// The header of the PNG file[0, size): CodecError if the signature or IHDR is
// missing, truncated, fails its CRC, or states a size or kind the
// specification forbids or beyond png_format's bounds.
PngInfo read_png_info(const uint8_t* file, size_t size);

// The samples of a supported PNG (PngInfo::supported()), row-major, channels
// interleaved: 8-bit into `samples8`, 16-bit into `samples16` (host order).
// CodecError if the kind is not supported or the file is truncated or corrupt.
struct PngImage {
  PngInfo info;
  std::vector<uint8_t> samples8;
  std::vector<uint16_t> samples16;
};
PngImage decode_png(const uint8_t* file, size_t size);

}  // namespace artseg::io
