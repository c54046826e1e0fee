// A PNG writer: non-interlaced greyscale (8 or 16-bit) or RGB (8-bit), each row
// filtered with the specification's heuristic (png_filter.hpp), the image data
// compressed by our deflate (zlib_stream.hpp), one IHDR, IDAT chunks, IEND.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace artseg::io {

// The PNG file of an 8-bit image with `channels` 1 (greyscale) or 3 (RGB);
// samples row-major, channels interleaved, width * height * channels of them.
std::vector<uint8_t> encode_png8(const uint8_t* samples, uint32_t width, uint32_t height, int channels);

// The PNG file of a 16-bit greyscale image (samples in host order).
std::vector<uint8_t> encode_png16(const uint16_t* samples, uint32_t width, uint32_t height);

}  // namespace artseg::io
