#include "cloud/mask_bits.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::cloud {

namespace {

// The bits of eight mask bytes, the first in bit 0.
uint8_t byte_of(const uint8_t* mask) {
  unsigned byte = 0;
  for (unsigned b = 0; b < 8; ++b) byte |= (mask[b] != 0 ? 1u : 0u) << b;
  return static_cast<uint8_t>(byte);
}

// For each byte of bits, its eight 0/1 values, the first from bit 0.
using SpreadTable = std::array<std::array<uint8_t, 8>, 256>;
constexpr SpreadTable make_spread_table() {
  SpreadTable table{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    for (unsigned b = 0; b < 8; ++b) table[byte][b] = static_cast<uint8_t>((byte >> b) & 1u);
  }
  return table;
}
constexpr SpreadTable kSpread = make_spread_table();

}  // namespace

size_t mask_bit_bytes(int width, int height) {
  if (width <= 0 || height <= 0) return 0;
  return (static_cast<size_t>(width) * static_cast<size_t>(height) + 7) / 8;
}

void pack_mask_bits(const uint8_t* mask, size_t stride, int width, int height, Span<uint8_t> bits) {
  std::fill(bits.begin(), bits.end(), uint8_t{0});
  if (width <= 0 || height <= 0 || bits.size() < mask_bit_bytes(width, height)) return;
  const auto w = static_cast<size_t>(width);
  if (w % 8 == 0) {
    // Each row starts on a byte: eight pixels make one byte.
    for (size_t v = 0; v < static_cast<size_t>(height); ++v) {
      const uint8_t* row = mask + v * stride;
      uint8_t* out = bits.data() + v * (w / 8);
      size_t u = 0;
#if defined(__SSE2__)
      // movemask takes the top bit of each byte, the first in bit 0: of the
      // cmpeq with 0, it is set where the pixel is 0.
      const __m128i zero = _mm_setzero_si128();
      for (; u + 16 <= w; u += 16) {
        const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + u));
        const auto set = static_cast<unsigned>(~_mm_movemask_epi8(_mm_cmpeq_epi8(x, zero))) & 0xffffu;
        out[u / 8] = static_cast<uint8_t>(set & 0xffu);
        out[u / 8 + 1] = static_cast<uint8_t>(set >> 8);
      }
#endif
      for (; u < w; u += 8) out[u / 8] = byte_of(row + u);
    }
    return;
  }
  for (size_t v = 0; v < static_cast<size_t>(height); ++v) {
    for (size_t u = 0; u < w; ++u) {
      if (mask[v * stride + u] == 0) continue;
      const size_t k = v * w + u;
      bits[k / 8] = static_cast<uint8_t>(bits[k / 8] | (1u << (k % 8)));
    }
  }
}

void unpack_mask_bits(Span<const uint8_t> bits, Span<uint8_t> values) {
  const size_t covered = std::min(values.size(), bits.size() * 8);
  size_t k = 0;
  for (; k + 8 <= covered; k += 8) std::memcpy(values.data() + k, kSpread[bits[k / 8]].data(), 8);
  for (; k < covered; ++k) values[k] = static_cast<uint8_t>((static_cast<unsigned>(bits[k / 8]) >> (k % 8)) & 1u);
  std::fill(values.begin() + covered, values.end(), uint8_t{0});
}

void set_nonzero_to(const uint8_t* in, uint8_t* out, size_t n, uint8_t on) {
  size_t i = 0;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const __m128i value = _mm_set1_epi8(static_cast<char>(on));
  for (; i + 16 <= n; i += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    // cmpeq gives 0xff where the byte is 0: andnot keeps `on` where it is not.
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_andnot_si128(_mm_cmpeq_epi8(x, zero), value));
  }
#endif
  for (; i < n; ++i) out[i] = in[i] != 0 ? on : uint8_t{0};
}

}  // namespace artseg::cloud
