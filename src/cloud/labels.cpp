#include "cloud/labels.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cloud/depth_blocks.hpp"
#include "cloud/depth_noise.hpp"
#include "cloud/depth_table.hpp"
#include "cloud/mask_bits.hpp"

namespace artseg::cloud {

namespace {

// Up to this radius the window ORs (log2(2r + 1) + 1 vectorised passes a
// pixel, window_or) serve; above it the running count (O(1) a pixel, scalar).
// Both give the same mask (tests/cloud/test_labels_normals.cpp).
constexpr int kMaxOrRadiusPx = 16;

// The running-count form: rows, then columns of the row result.
void dilate_by_counting(const MaskView& mask, int radius_px, Span<uint8_t> temp, Span<uint8_t> out) {
  const int w = mask.width;
  const int h = mask.height;
  const auto at = [w](int u, int v) {
    return static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
  };
  for (int v = 0; v < h; ++v) {
    int count = 0;
    for (int u = 0; u < std::min(radius_px, w); ++u) count += mask.at(u, v) ? 1 : 0;
    for (int u = 0; u < w; ++u) {
      if (u + radius_px < w && mask.at(u + radius_px, v)) ++count;
      if (u - radius_px - 1 >= 0 && mask.at(u - radius_px - 1, v)) --count;
      temp[at(u, v)] = count > 0 ? 1 : 0;
    }
  }
  for (int u = 0; u < w; ++u) {
    int count = 0;
    for (int v = 0; v < std::min(radius_px, h); ++v) count += temp[at(u, v)];
    for (int v = 0; v < h; ++v) {
      if (v + radius_px < h) count += temp[at(u, v + radius_px)];
      if (v - radius_px - 1 >= 0) count -= temp[at(u, v - radius_px - 1)];
      out[at(u, v)] = count > 0 ? 1 : 0;
    }
  }
}

// dst[i] |= src[i] for i < n: sixteen bytes at a time (SSE2), then eight, then
// one (an OR of bytes: every path gives the same bytes). src may overlap dst
// at src > dst (window_or's in-place passes): chunks go in increasing order,
// each loaded before it is stored, so every src byte read is not yet rewritten.
void or_into(uint8_t* dst, const uint8_t* src, size_t n) {
  size_t i = 0;
#if defined(__SSE2__)
  for (; i + 16 <= n; i += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(dst + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_or_si128(a, b));
  }
#endif
  for (; i + 8 <= n; i += 8) {
    uint64_t a = 0;
    uint64_t b = 0;
    std::memcpy(&a, dst + i, 8);
    std::memcpy(&b, src + i, 8);
    a |= b;
    std::memcpy(dst + i, &a, 8);
  }
  for (; i < n; ++i) dst[i] = static_cast<uint8_t>(dst[i] | src[i]);
}

// A window OR by doubling: pass(shift) ORs into each element the one `shift`
// after it (those that exist), in place and in increasing order (so it reads
// elements not yet rewritten); after passes of 1, 2, 4, ... up to the largest
// power of two P <= length and one at the remaining offset length - P < P (the
// two windows of P overlap), element y is the OR of elements y .. y + length - 1:
// the set length - 1 shifted copies would OR, in about log2(length) passes.
template <typename Pass>
void window_or(size_t length, const Pass& pass) {
  size_t covered = 1;
  while (2 * covered <= length) {
    pass(covered);
    covered *= 2;
  }
  if (covered < length) pass(length - covered);
}

// The OR form: the mask as 0/1 rows (in out); each row's window OR across
// columns (into temp), then across rows (into out). For a window of 2r + 1 the
// forward window at x - r is the centred one; the first r columns (rows) are
// ORs of a prefix, made first from the rows as they were.
void dilate_by_or(const MaskView& mask, int radius_px, Span<uint8_t> temp, Span<uint8_t> out) {
  const int w = mask.width;
  const int h = mask.height;
  const auto width = static_cast<size_t>(w);
  const auto height = static_cast<size_t>(h);
  const auto r = static_cast<size_t>(radius_px);
  const size_t window = 2 * r + 1;
  for (size_t v = 0; v < height; ++v) {
    const uint8_t* in_row = mask.values + v * mask.stride;
    uint8_t* row = out.data() + v * width;
    set_nonzero_to(in_row, row, width, 1);
    uint8_t* grown = temp.data() + v * width;
    // Columns x < r: the OR of columns 0 .. x + r.
    uint8_t prefix = 0;
    for (size_t x = 0; x < std::min(r, width); ++x) prefix = static_cast<uint8_t>(prefix | row[x]);
    for (size_t x = 0; x < std::min(r, width); ++x) {
      if (x + r < width) prefix = static_cast<uint8_t>(prefix | row[x + r]);
      grown[x] = prefix;
    }
    // Columns x >= r: the forward window at x - r.
    window_or(window, [&](size_t shift) {
      if (shift < width) or_into(row, row + shift, width - shift);
    });
    if (r < width) std::memcpy(grown + r, row, width - r);
  }
  // Rows v < r: the OR of rows 0 .. v + r, each from the one before.
  for (size_t v = 0; v < std::min(r, height); ++v) {
    uint8_t* row = out.data() + v * width;
    if (v == 0) {
      std::memcpy(row, temp.data(), width);
      for (size_t y = 1; y < std::min(r, height); ++y) or_into(row, temp.data() + y * width, width);
    } else {
      std::memcpy(row, row - width, width);
    }
    if (v + r < height) or_into(row, temp.data() + (v + r) * width, width);
  }
  // Rows v >= r: the forward window at v - r.
  window_or(window, [&](size_t shift) {
    for (size_t y = 0; y + shift < height; ++y) or_into(temp.data() + y * width, temp.data() + (y + shift) * width, width);
  });
  if (r < height) std::memcpy(out.data() + r * width, temp.data(), (height - r) * width);
}

}  // namespace

void dilate_mask(const MaskView& mask, int radius_px, Span<uint8_t> temp, Span<uint8_t> out) {
  if (mask.width <= 0 || mask.height <= 0) return;
  if (radius_px <= kMaxOrRadiusPx) {
    dilate_by_or(mask, std::max(0, radius_px), temp, out);
  } else {
    dilate_by_counting(mask, radius_px, temp, out);
  }
}

namespace {

// True when some background pixel within the search window has a depth within
// threshold of z (the centre first: the common case costs one comparison).
template <typename BackgroundAt>
bool matches_background(const BackgroundAt& background_at, int width, int height, int u, int v, float z,
                        double threshold, const LabelSettings& settings) {
  const auto near = [&](int x, int y) {
    const float z_bg = background_at(x, y);
    return z_bg > 0.0f && std::abs(static_cast<double>(z - z_bg)) <= threshold;
  };
  if (near(u, v)) return true;
  const int r = settings.static_search_px;
  for (int y = std::max(0, v - r); y <= std::min(height - 1, v + r); ++y) {
    for (int x = std::max(0, u - r); x <= std::min(width - 1, u + r); ++x) {
      if (near(x, y)) return true;
    }
  }
  return false;
}

// The direct form's implementation: frame_at / background_at(u, v) give the
// valid depth in metres, or 0. The table form (label_pixels with a
// DepthTable, below) is the same rule written out by rows; a test in
// tests/cloud/test_labels_normals.cpp compares the two.
template <typename FrameAt, typename BackgroundAt>
void label_with(const FrameAt& frame_at, const BackgroundAt& background_at, int w, int h,
                const MaskView& person, const LabelSettings& settings, Span<uint8_t> scratch,
                Span<PixelLabel> labels_out) {
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  const bool have_person = person.present();
  if (have_person) {
    Span<uint8_t> grown = scratch;
    // The dilation needs a second buffer: use the label storage as temp.
    Span<uint8_t> temp(reinterpret_cast<uint8_t*>(labels_out.data()), pixels);
    dilate_mask(person, std::max(0, settings.person_grow_px), temp, grown);
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t k = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      const float z = frame_at(u, v);
      PixelLabel label = PixelLabel::kInvalid;
      if (z > 0.0f) {
        if (have_person && scratch[k] != 0) {
          label = PixelLabel::kPerson;
        } else {
          // The threshold is at least static_min_threshold_m: a centre match
          // within that needs no noise model (the common, static case).
          const float z_bg = background_at(u, v);
          if (z_bg > 0.0f && std::abs(static_cast<double>(z - z_bg)) <= settings.static_min_threshold_m) {
            label = PixelLabel::kStatic;
          } else {
            const double threshold =
                static_threshold_m(z, settings.static_min_threshold_m, settings.static_sigma_factor);
            label = matches_background(background_at, w, h, u, v, z, threshold, settings) ? PixelLabel::kStatic
                                                                                           : PixelLabel::kDynamic;
          }
        }
      }
      labels_out[k] = label;
    }
  }
}

}  // namespace

void label_pixels(const DepthView& frame, const DepthView& background, const MaskView& person,
                  const LabelSettings& settings, Span<uint8_t> scratch,
                  Span<PixelLabel> labels_out) {
  const auto frame_at = [&](int u, int v) { return depth_or_zero_m(frame.at(u, v), frame.unit_m, settings); };
  const auto background_at = [&](int u, int v) {
    return depth_or_zero_m(background.at(u, v), background.unit_m, settings);
  };
  label_with(frame_at, background_at, frame.width, frame.height, person, settings, scratch, labels_out);
}

void label_pixels(const DepthView& frame, const DepthView& background, const MaskView& person,
                  const DepthTable& table, const LabelSettings& settings, Span<uint8_t> scratch,
                  Span<PixelLabel> labels_out, const DepthBlocks* background_blocks) {
  const int w = frame.width;
  const int h = frame.height;
  const DepthBlocks* blocks =
      background_blocks != nullptr && background_blocks->covers(w, h) && settings.static_search_px >= 0
          ? background_blocks
          : nullptr;
  const auto width = static_cast<size_t>(w);
  const size_t pixels = width * static_cast<size_t>(h);
  const bool have_person = person.present();
  if (have_person) {
    Span<PixelLabel> temp_labels = labels_out;
    Span<uint8_t> temp(reinterpret_cast<uint8_t*>(temp_labels.data()), pixels);
    dilate_mask(person, std::max(0, settings.person_grow_px), temp, scratch);
  }
  // label_with's tests, row by row, each depth difference compared as a
  // float with the largest float within the double threshold (the same
  // outcome, see float_at_most).
  const float centre_bound_m = float_at_most(settings.static_min_threshold_m);
  const int r = settings.static_search_px;
  // One pixel's label (row v, with its rows' pointers).
  const auto label_at = [&](int u, int v, const uint16_t* frame_row, const uint16_t* background_row,
                            const uint8_t* person_row) {
    const float z = table.metres(frame_row[u]);
    if (!(z > 0.0f)) return PixelLabel::kInvalid;
    if (person_row != nullptr && person_row[u] != 0) return PixelLabel::kPerson;
    const float z_bg = table.metres(background_row[u]);
    if (z_bg > 0.0f && std::abs(z - z_bg) <= centre_bound_m) return PixelLabel::kStatic;
    const float bound_m =
        float_at_most(static_threshold_m(z, settings.static_min_threshold_m, settings.static_sigma_factor));
    const auto near = [&](int x, int y) {
      const float z_near = table.metres(background.at(x, y));
      return z_near > 0.0f && std::abs(z - z_near) <= bound_m;
    };
    if (near(u, v)) return PixelLabel::kStatic;
    const int x0 = std::max(0, u - r), x1 = std::min(w - 1, u + r);
    const int y0 = std::max(0, v - r), y1 = std::min(h - 1, v + r);
    if (blocks != nullptr && !blocks->range_of(x0, y0, x1, y1).may_hold(z, bound_m)) return PixelLabel::kDynamic;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (near(x, y)) return PixelLabel::kStatic;
      }
    }
    return PixelLabel::kDynamic;
  };
#if defined(__SSE2__)
  // The eight-pixel path below needs the table's margin for these labels' threshold.
  const bool shortcut_ok = table.has_valid_interval() && table.centre_count_margin() >= 0 &&
                           table.centre_threshold_m() == settings.static_min_threshold_m;
#endif
  for (int v = 0; v < h; ++v) {
    const uint16_t* frame_row = frame.counts + static_cast<size_t>(v) * frame.stride;
    const uint16_t* background_row = background.counts + static_cast<size_t>(v) * background.stride;
    const uint8_t* person_row = have_person ? scratch.data() + static_cast<size_t>(v) * width : nullptr;
    PixelLabel* out = labels_out.data() + static_cast<size_t>(v) * width;
    int u = 0;
#if defined(__SSE2__)
    if (shortcut_ok) {
      // Eight pixels on their counts: invalid (count outside the valid
      // interval), person, or static at the centre (the background's count
      // valid and within centre_count_margin: the table checked that every
      // such pair passes the float test). The same labels as label_at; a
      // pixel none of these decide goes through label_at.
      const __m128i flip = _mm_set1_epi16(static_cast<short>(0x8000));  // unsigned order as signed
      const __m128i low = _mm_xor_si128(_mm_set1_epi16(static_cast<short>(table.valid_low())), flip);
      const __m128i high = _mm_xor_si128(_mm_set1_epi16(static_cast<short>(table.valid_high())), flip);
      const __m128i margin = _mm_set1_epi16(static_cast<short>(table.centre_count_margin()));
      const __m128i zero = _mm_setzero_si128();
      const auto valid_of = [&](__m128i counts) {
        const __m128i c = _mm_xor_si128(counts, flip);
        return _mm_andnot_si128(_mm_or_si128(_mm_cmplt_epi16(c, low), _mm_cmpgt_epi16(c, high)),
                                _mm_set1_epi16(-1));
      };
      for (; u + 8 <= w; u += 8) {
        const __m128i f = _mm_loadu_si128(reinterpret_cast<const __m128i*>(frame_row + u));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(background_row + u));
        const __m128i valid = valid_of(f);
        __m128i person16 = zero;
        if (person_row != nullptr) {
          const __m128i p8 = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(person_row + u));
          person16 = _mm_andnot_si128(_mm_cmpeq_epi16(_mm_unpacklo_epi8(p8, p8), zero), _mm_set1_epi16(-1));
        }
        const __m128i difference = _mm_or_si128(_mm_subs_epu16(f, b), _mm_subs_epu16(b, f));
        const __m128i centre = _mm_and_si128(valid_of(b), _mm_cmpeq_epi16(_mm_subs_epu16(difference, margin), zero));
        const __m128i persons = _mm_and_si128(valid, person16);
        const __m128i statics = _mm_andnot_si128(person16, _mm_and_si128(valid, centre));
        const __m128i decided = _mm_or_si128(_mm_andnot_si128(valid, _mm_set1_epi16(-1)), _mm_or_si128(persons, statics));
        const __m128i labels16 =
            _mm_or_si128(_mm_and_si128(persons, _mm_set1_epi16(static_cast<short>(PixelLabel::kPerson))),
                         _mm_and_si128(statics, _mm_set1_epi16(static_cast<short>(PixelLabel::kStatic))));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(out + u), _mm_packus_epi16(labels16, labels16));
        // The pixels the counts do not decide (two mask bits per 16-bit lane).
        for (int open = ~_mm_movemask_epi8(decided) & 0xFFFF; open != 0; open &= open - 1) {
          const int k = u + __builtin_ctz(static_cast<unsigned>(open)) / 2;
          out[k] = label_at(k, v, frame_row, background_row, person_row);
          open &= open - 1;  // the lane's second bit
        }
      }
    }
#endif
    for (; u < w; ++u) out[u] = label_at(u, v, frame_row, background_row, person_row);
  }
}

void add_person_labels(const MaskView& person, const LabelSettings& settings, Span<uint8_t> temp,
                       Span<uint8_t> grown, Span<PixelLabel> labels) {
  if (!person.present()) return;
  dilate_mask(person, std::max(0, settings.person_grow_px), temp, grown);
  const size_t pixels = static_cast<size_t>(person.width) * static_cast<size_t>(person.height);
  for (size_t k = 0; k < pixels; ++k) {
    if (grown[k] != 0 && labels[k] != PixelLabel::kInvalid) labels[k] = PixelLabel::kPerson;
  }
}

}  // namespace artseg::cloud
