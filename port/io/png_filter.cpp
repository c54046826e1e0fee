#include "io/png_filter.hpp"

#include <cstring>
#include <string>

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
  if (pa <= pb && pa <= pc) return static_cast<uint8_t>(a);
  return static_cast<uint8_t>(pb <= pc ? b : c);
}

inline uint8_t add(uint8_t x, int predictor) { return static_cast<uint8_t>(x + predictor); }
inline uint8_t sub(uint8_t x, int predictor) { return static_cast<uint8_t>(x - predictor); }

}  // namespace

void unfilter_row(uint8_t type, uint8_t* row, const uint8_t* prior, size_t n, size_t bpp) {
  const size_t first = bpp < n ? bpp : n;
  switch (type) {
    case pf::kFilterNone: return;
    case pf::kFilterSub:
      for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], row[i - bpp]);
      return;
    case pf::kFilterUp:
      for (size_t i = 0; i < n; ++i) row[i] = add(row[i], prior[i]);
      return;
    case pf::kFilterAverage:
      for (size_t i = 0; i < first; ++i) row[i] = add(row[i], prior[i] >> 1);
      for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], (row[i - bpp] + prior[i]) >> 1);
      return;
    case pf::kFilterPaeth:
      for (size_t i = 0; i < first; ++i) row[i] = add(row[i], prior[i]);  // a = c = 0: Paeth picks b
      for (size_t i = bpp; i < n; ++i) row[i] = add(row[i], paeth(row[i - bpp], prior[i], prior[i - bpp]));
      return;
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

uint8_t choose_filter(const uint8_t* row, const uint8_t* prior, size_t n, size_t bpp, uint8_t* out, uint8_t* scratch) {
  uint8_t best = pf::kFilterNone;
  uint64_t best_sum = UINT64_MAX;
  for (uint8_t type = 0; type < pf::kFilterTypes; ++type) {
    filter_row(type, row, prior, n, bpp, scratch);
    uint64_t sum = 0;
    for (size_t i = 0; i < n; ++i) sum += scratch[i] < 128 ? scratch[i] : 256u - scratch[i];
    if (sum < best_sum) {
      best_sum = sum;
      best = type;
      if (n > 0) std::memcpy(out, scratch, n);
    }
  }
  return best;
}

}  // namespace artseg::io
