#include "io/adler32.hpp"

namespace artseg::io {
namespace {

constexpr uint32_t kModulus = 65521;  // the largest prime below 2^16 (RFC 1950)
// The most bytes summed before a reduction keeps s2 within 32 bits:
// 255 n (n + 1) / 2 + (n + 1) (kModulus - 1) <= 2^32 - 1 holds up to n = 5552.
constexpr size_t kBytesPerReduction = 5552;

}  // namespace

uint32_t adler32(uint32_t adler, const uint8_t* data, size_t size) {
  uint32_t s1 = adler & 0xFFFFu;
  uint32_t s2 = adler >> 16;
  while (size > 0) {
    const size_t n = size < kBytesPerReduction ? size : kBytesPerReduction;
    for (size_t i = 0; i < n; ++i) {
      s1 += data[i];
      s2 += s1;
    }
    s1 %= kModulus;
    s2 %= kModulus;
    data += n;
    size -= n;
  }
  return s2 << 16 | s1;
}

}  // namespace artseg::io
