#include "io/png_filter.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "io/codec_error.hpp"
#include "io/png_format.hpp"

namespace artseg::io {
namespace {

namespace pf = png_format;

// The Paeth predictor (section 9.4): of a, b, c the one nearest to a + b - c,
// ties in the order a, b, c.
inline uint8_t paeth(int a, int b, int c) {
  const int pa = b > c ? b - c : c - b;          // |p - a| with p = a + b - c
  const int pb = a > c ? a - c : c - a;          // |p - b|
  const int pc = (a + b - 2 * c) < 0 ? 2 * c - a - b : a + b - 2 * c;  // |p - c|
  const int b_or_c = pb <= pc ? b : c;
  return static_cast<uint8_t>(pa <= pb && pa <= pc ? a : b_or_c);
}

inline uint8_t add(uint8_t x, int predictor) { return static_cast<uint8_t>(x + predictor); }
inline uint8_t sub(uint8_t x, int predictor) { return static_cast<uint8_t>(x - predictor); }

// Sub, Average and Paeth with the left (and upper-left) pixel carried in locals:
// each byte depends on the one bpp before it, and a reload of a byte just
// stored would wait on the store.
template <uint8_t Type, size_t Bpp>
void unfilter_left(uint8_t* row, const uint8_t* prior, size_t n) {
  std::array<uint8_t, Bpp> a{};  // left
  std::array<uint8_t, Bpp> c{};  // upper left
  for (size_t i = 0; i + Bpp <= n; i += Bpp) {
    for (size_t k = 0; k < Bpp; ++k) {
      const uint8_t b = prior[i + k];
      uint8_t x = row[i + k];
      if constexpr (Type == pf::kFilterSub) {
        x = add(x, a[k]);
      } else if constexpr (Type == pf::kFilterAverage) {
        x = add(x, (a[k] + b) >> 1);
      } else {
        x = add(x, paeth(a[k], b, c[k]));
      }
      row[i + k] = x;
      a[k] = x;
      c[k] = b;
    }
  }
}

template <uint8_t Type>
void unfilter_left_bpp(uint8_t* row, const uint8_t* prior, size_t n, size_t bpp) {
  switch (bpp) {
    case 1: return unfilter_left<Type, 1>(row, prior, n);
    case 2: return unfilter_left<Type, 2>(row, prior, n);
    case 3: return unfilter_left<Type, 3>(row, prior, n);
    default: return unfilter_left<Type, 4>(row, prior, n);
  }
}

void unfilter_left_any(uint8_t type, uint8_t* row, const uint8_t* prior, size_t n, size_t bpp) {
  const size_t first = bpp < n ? bpp : n;
  if (type == pf::kFilterSub) {
    for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], row[i - bpp]);
  } else if (type == pf::kFilterAverage) {
    for (size_t i = 0; i < first; ++i) row[i] = add(row[i], prior[i] >> 1);
    for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], (row[i - bpp] + prior[i]) >> 1);
  } else {
    for (size_t i = 0; i < first; ++i) row[i] = add(row[i], prior[i]);  // a = c = 0: Paeth picks b
    for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], paeth(row[i - bpp], prior[i], prior[i - bpp]));
  }
}

// Up: each byte plus the one above (16 at a time with SSE2; byte adds wrap the same way).
void unfilter_up(uint8_t* row, const uint8_t* prior, size_t n) {
  size_t i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= n; i += 16) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prior + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row + i), _mm_add_epi8(x, b));
  }
#endif
  for (; i < n; ++i) row[i] = add(row[i], prior[i]);
}

#if defined(__SSE2__)
// Sub of rows of 1 or 2 bytes per pixel (8- and 16-bit greyscale, 8-bit grey
// with alpha, palette and sub-byte rows alike; n >= 16): row[i] +=
// row[i - bpp] is a running sum per byte position modulo bpp, taken 16 bytes
// at a time: the block's running sums by shifted adds (bpp, 2 bpp, 4 bpp, ...
// bytes), plus the last pixel of the block before. Byte adds wrap modulo 256,
// so the order of the additions does not change a byte.
void unfilter_sub_sse2(uint8_t* row, size_t n, size_t bpp) {
  __m128i carry = _mm_setzero_si128();  // the first pixel has no left neighbour
  size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i));
    if (bpp == 1) x = _mm_add_epi8(x, _mm_slli_si128(x, 1));
    x = _mm_add_epi8(x, _mm_slli_si128(x, 2));
    x = _mm_add_epi8(x, _mm_slli_si128(x, 4));
    x = _mm_add_epi8(x, _mm_slli_si128(x, 8));
    x = _mm_add_epi8(x, carry);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row + i), x);
    // The block's last pixel in every pixel position, for the next block.
    const __m128i last = bpp == 1 ? _mm_unpackhi_epi8(x, x) : x;  // bpp 1: byte 15 doubled into word 7
    carry = _mm_shuffle_epi32(_mm_shufflehi_epi16(last, 0xFF), 0xFF);  // word 7 everywhere
  }
  for (; i < n; ++i) row[i] = add(row[i], row[i - bpp]);
}
#endif

// Whether row[0, n) is all zeros (with SSE2, 16 bytes ORed at a time).
bool all_zero(const uint8_t* row, size_t n) {
  size_t i = 0;
#if defined(__SSE2__)
  __m128i any = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) any = _mm_or_si128(any, _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i)));
  if (_mm_movemask_epi8(_mm_cmpeq_epi8(any, _mm_setzero_si128())) != 0xFFFF) return false;
#endif
  for (; i < n; ++i) {
    if (row[i] != 0) return false;
  }
  return true;
}

}  // namespace

void unfilter_row(uint8_t type, uint8_t* row, const uint8_t* prior, size_t n, size_t bpp) {
  switch (type) {
    case pf::kFilterNone: return;
    case pf::kFilterUp: return unfilter_up(row, prior, n);
    case pf::kFilterSub:
#if defined(__SSE2__)
      if ((bpp == 1 || bpp == 2) && n >= 16) return unfilter_sub_sse2(row, n, bpp);
#endif
      [[fallthrough]];
    case pf::kFilterAverage:
    case pf::kFilterPaeth:
      // Rows of 8 and 16-bit samples are whole pixels; other rows take the general loop.
      if (n % bpp != 0) return unfilter_left_any(type, row, prior, n, bpp);
      if (bpp > 4) return unfilter_left_any(type, row, prior, n, bpp);
      return type == pf::kFilterSub       ? unfilter_left_bpp<pf::kFilterSub>(row, prior, n, bpp)
             : type == pf::kFilterAverage ? unfilter_left_bpp<pf::kFilterAverage>(row, prior, n, bpp)
                                          : unfilter_left_bpp<pf::kFilterPaeth>(row, prior, n, bpp);
    default: throw CodecError("invalid PNG filter type " + std::to_string(type));
  }
}

void filter_row(uint8_t type, const uint8_t* row, const uint8_t* prior, size_t n, size_t bpp, uint8_t* out) {
  const size_t first = bpp < n ? bpp : n;
  switch (type) {
    case pf::kFilterSub:
      for (size_t i = 0; i < first; ++i) out[i] = row[i];
      for (size_t i = bpp; i < n; ++i) out[i] = sub(row[i], row[i - bpp]);
      return;
    case pf::kFilterUp:
      for (size_t i = 0; i < n; ++i) out[i] = sub(row[i], prior[i]);
      return;
    case pf::kFilterAverage:
      for (size_t i = 0; i < first; ++i) out[i] = sub(row[i], prior[i] >> 1);
      for (size_t i = bpp; i < n; ++i) out[i] = sub(row[i], (row[i - bpp] + prior[i]) >> 1);
      return;
    case pf::kFilterPaeth:
      for (size_t i = 0; i < first; ++i) out[i] = sub(row[i], prior[i]);
      for (size_t i = bpp; i < n; ++i) out[i] = sub(row[i], paeth(row[i - bpp], prior[i], prior[i - bpp]));
      return;
    default:
      if (n > 0) std::memcpy(out, row, n);
      return;
  }
}

uint8_t choose_filter(const uint8_t* row, const uint8_t* prior, size_t n, size_t bpp, uint8_t* out) {
  // A row of zeros (None) or a copy of the one above (Up) sums to 0, which no
  // filter beats: most rows of a mask. Checked first, by a cheap comparison.
  if (all_zero(row, n)) {
    filter_row(pf::kFilterNone, row, prior, n, bpp, out);
    return pf::kFilterNone;
  }
  if (std::equal(row, row + n, prior)) {
    filter_row(pf::kFilterUp, row, prior, n, bpp, out);
    return pf::kFilterUp;
  }
  // The five sums in one pass (the filtered bytes are not stored), then the winner is written.
  std::array<uint64_t, pf::kFilterTypes> sum{};
  const auto add_pixel = [&sum](int x, int a, int b, int c) {
    const auto magnitude = [](int filtered) {
      const int byte = filtered & 0xFF;
      return static_cast<uint64_t>(byte < 128 ? byte : 256 - byte);
    };
    sum[pf::kFilterNone] += magnitude(x);
    sum[pf::kFilterSub] += magnitude(x - a);
    sum[pf::kFilterUp] += magnitude(x - b);
    sum[pf::kFilterAverage] += magnitude(x - ((a + b) >> 1));
    sum[pf::kFilterPaeth] += magnitude(x - paeth(a, b, c));
  };
  const size_t first = bpp < n ? bpp : n;
  for (size_t i = 0; i < first; ++i) add_pixel(row[i], 0, prior[i], 0);
  for (size_t i = bpp; i < n; ++i) add_pixel(row[i], row[i - bpp], prior[i], prior[i - bpp]);
  uint8_t best = pf::kFilterNone;
  for (uint8_t type = 1; type < pf::kFilterTypes; ++type) {
    if (sum[type] < sum[best]) best = type;
  }
  filter_row(best, row, prior, n, bpp, out);
  return best;
}

}  // namespace artseg::io
