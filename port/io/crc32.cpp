#include "io/crc32.hpp"

#include <array>

namespace artseg::io {
namespace {

constexpr uint32_t kReflectedPolynomial = 0xEDB88320u;
constexpr size_t kSlices = 4;  // bytes per step: table t advances a byte t steps further

using CrcTables = std::array<std::array<uint32_t, 256>, kSlices>;

constexpr CrcTables make_tables() {
  CrcTables t{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? kReflectedPolynomial ^ (c >> 1) : c >> 1;
    t[0][n] = c;
  }
  for (size_t s = 1; s < kSlices; ++s) {
    for (size_t n = 0; n < 256; ++n) t[s][n] = (t[s - 1][n] >> 8) ^ t[0][t[s - 1][n] & 0xFFu];
  }
  return t;
}

constexpr CrcTables kTables = make_tables();

}  // namespace

uint32_t crc32(uint32_t crc, const uint8_t* data, size_t size) {
  uint32_t c = ~crc;
  size_t i = 0;
  // Four bytes per step ("slicing"): the same CRC as one byte at a time.
  for (; i + kSlices <= size; i += kSlices) {
    c ^= static_cast<uint32_t>(data[i]) | static_cast<uint32_t>(data[i + 1]) << 8 |
         static_cast<uint32_t>(data[i + 2]) << 16 | static_cast<uint32_t>(data[i + 3]) << 24;
    c = kTables[3][c & 0xFFu] ^ kTables[2][(c >> 8) & 0xFFu] ^ kTables[1][(c >> 16) & 0xFFu] ^
        kTables[0][c >> 24];
  }
  for (; i < size; ++i) c = kTables[0][(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return ~c;
}

}  // namespace artseg::io
