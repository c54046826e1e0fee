// PNG's five scanline filters (W3C PNG specification section 9): None, Sub, Up,
// Average and Paeth, each predicting a byte from its left (a), upper (b) and
// upper-left (c) neighbours, `bpp` bytes per pixel apart.
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::io {

// Undoes filter `type` on row[0, n) in place; `prior` is the previous
// unfiltered row (all zeros for the first). CodecError for a type above 4.
void unfilter_row(uint8_t type, uint8_t* row, const uint8_t* prior, size_t n, size_t bpp);

// Filters row[0, n) with `type` into out[0, n).
void filter_row(uint8_t type, const uint8_t* row, const uint8_t* prior, size_t n, size_t bpp, uint8_t* out);

// The type the specification's heuristic picks (section 12.8): the least sum of
// the filtered bytes taken as signed magnitudes. On return out[0, n) holds the
// row filtered with the chosen type.
uint8_t choose_filter(const uint8_t* row, const uint8_t* prior, size_t n, size_t bpp, uint8_t* out);

}  // namespace artseg::io
