#include "io/crc32.hpp"

#include <array>

namespace artseg::io {
namespace {

constexpr uint32_t kReflectedPolynomial = 0xEDB88320u;
constexpr size_t kSlices = 8;  // bytes per step: table t advances a byte t steps further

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
  const auto word = [data](size_t at) {
    return static_cast<uint32_t>(data[at]) | static_cast<uint32_t>(data[at + 1]) << 8 |
           static_cast<uint32_t>(data[at + 2]) << 16 | static_cast<uint32_t>(data[at + 3]) << 24;
  };
  // Eight bytes per step ("slicing"): the same CRC as one byte at a time.
  for (; i + kSlices <= size; i += kSlices) {
    c ^= word(i);
    const uint32_t next = word(i + 4);
    c = kTables[7][c & 0xFFu] ^ kTables[6][(c >> 8) & 0xFFu] ^ kTables[5][(c >> 16) & 0xFFu] ^
        kTables[4][c >> 24] ^ kTables[3][next & 0xFFu] ^ kTables[2][(next >> 8) & 0xFFu] ^
        kTables[1][(next >> 16) & 0xFFu] ^ kTables[0][next >> 24];
  }
  for (; i < size; ++i) c = kTables[0][(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return ~c;
}

}  // namespace artseg::io
