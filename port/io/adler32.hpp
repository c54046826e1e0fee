// Adler-32, the check value that ends a zlib stream (RFC 1950 section 8.2).
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::io {

// The Adler-32 of `size` bytes continuing from `adler` (1 to start).
uint32_t adler32(uint32_t adler, const uint8_t* data, size_t size);

}  // namespace artseg::io
