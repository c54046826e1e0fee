#include "io/adler32.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace artseg::io {
namespace {

constexpr uint32_t kModulus = 65521;  // the largest prime below 2^16 (RFC 1950)
// The most bytes summed before a reduction keeps s2 within 32 bits:
// 255 n (n + 1) / 2 + (n + 1) (kModulus - 1) <= 2^32 - 1 holds up to n = 5552.
constexpr size_t kBytesPerReduction = 5552;
constexpr size_t kBlockBytes = 16;

#if defined(__SSE2__)
// The sums of m = 16 * blocks bytes, sixteen at a time, added to s1 and s2
// without reduction: s1 += sum b_k, s2 += m s1 + sum (m - k) b_k, where
// (m - k) = 16 (blocks - 1 - B) + (16 - i) for byte i of block B. The first
// term is 16 times the sum, over the blocks, of the bytes before each block
// (prior); the second the bytes weighted 16 ... 1 within their block. The
// lanes add modulo 2^32 and the true totals stay below 2^32 (the bound above),
// so the result is the byte-at-a-time loop's, integer for integer.
void add_blocks(const uint8_t* data, size_t blocks, uint32_t& s1, uint32_t& s2) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i weights_low = _mm_setr_epi16(16, 15, 14, 13, 12, 11, 10, 9);
  const __m128i weights_high = _mm_setr_epi16(8, 7, 6, 5, 4, 3, 2, 1);
  __m128i sum = zero;       // the bytes so far (psadbw: in lanes 0 and 2)
  __m128i prior = zero;     // sum of `sum` before each block
  __m128i weighted = zero;  // the in-block weighted bytes
  for (size_t b = 0; b < blocks; ++b) {
    const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + b * kBlockBytes));
    prior = _mm_add_epi32(prior, sum);
    sum = _mm_add_epi32(sum, _mm_sad_epu8(bytes, zero));
    const __m128i low = _mm_unpacklo_epi8(bytes, zero);
    const __m128i high = _mm_unpackhi_epi8(bytes, zero);
    weighted = _mm_add_epi32(weighted, _mm_add_epi32(_mm_madd_epi16(low, weights_low),
                                                     _mm_madd_epi16(high, weights_high)));
  }
  const auto lanes = [](__m128i v) {
    const __m128i pairs = _mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    const __m128i all = _mm_add_epi32(pairs, _mm_shuffle_epi32(pairs, _MM_SHUFFLE(2, 3, 0, 1)));
    return static_cast<uint32_t>(_mm_cvtsi128_si32(all));
  };
  const auto m = static_cast<uint32_t>(blocks * kBlockBytes);
  s2 += m * s1 + uint32_t{16} * lanes(prior) + lanes(weighted);
  s1 += lanes(sum);
}
#endif

}  // namespace

uint32_t adler32(uint32_t adler, const uint8_t* data, size_t size) {
  uint32_t s1 = adler & 0xFFFFu;
  uint32_t s2 = adler >> 16;
  while (size > 0) {
    const size_t n = size < kBytesPerReduction ? size : kBytesPerReduction;
    size_t i = 0;
#if defined(__SSE2__)
    const size_t blocks = n / kBlockBytes;
    add_blocks(data, blocks, s1, s2);
    i = blocks * kBlockBytes;
#endif
    for (; i < n; ++i) {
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
