// A pixel mask packed one bit a pixel (the frame buffer's person masks): pixel
// k = v * width + u is bit k % 8 of byte k / 8.
#pragma once

#include <cstddef>
#include <cstdint>

#include "util/span.hpp"

namespace artseg::cloud {

// Sets bits (at least (width * height + 7) / 8 bytes) from mask (non-zero =
// set; rows stride bytes apart); bits past the last pixel are 0.
void pack_mask_bits(const uint8_t* mask, size_t stride, int width, int height, Span<uint8_t> bits);

}  // namespace artseg::cloud
