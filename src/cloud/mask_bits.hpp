// A pixel mask packed one bit a pixel (the frame buffer's person masks, the
// CLI's held frames): pixel k = v * width + u is bit k % 8 of byte k / 8. And
// a mask's bytes made two-valued.
#pragma once

#include <cstddef>
#include <cstdint>

#include "util/span.hpp"

namespace artseg::cloud {

// The bytes pack_mask_bits needs for width x height pixels.
size_t mask_bit_bytes(int width, int height);

// Sets bits from mask (non-zero = set; rows stride bytes apart); bits past the
// last pixel are 0. bits shorter than mask_bit_bytes(width, height): all 0.
void pack_mask_bits(const uint8_t* mask, size_t stride, int width, int height, Span<uint8_t> bits);

// values[k] = bit k of bits (0 or 1) for every k < values.size(); a pixel
// beyond the bits reads 0.
void unpack_mask_bits(Span<const uint8_t> bits, Span<uint8_t> values);

// out[i] = in[i] != 0 ? on : 0 for i < n (in == out allowed), sixteen bytes at
// a time with SSE2.
void set_nonzero_to(const uint8_t* in, uint8_t* out, size_t n, uint8_t on);

}  // namespace artseg::cloud
