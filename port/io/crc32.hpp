// CRC-32 of PNG chunks (ISO 3309 / ITU-T V.42, the polynomial 0xEDB88320 in
// reflected form; PNG specification section 5.5, W3C PNG 3rd edition annex D).
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::io {

// The CRC of `size` bytes continuing from `crc` (0 to start): crc32(crc32(0, a), b)
// is the CRC of a followed by b.
uint32_t crc32(uint32_t crc, const uint8_t* data, size_t size);

}  // namespace artseg::io
