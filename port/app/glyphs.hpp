// The bitmap font of the overlay captions: our own 5x9 glyphs for printable
// ASCII (32..126), each in a 6x10 cell (one column and one row of spacing).
// Rows 0..6 stand on the baseline (capitals and digits fill them, lowercase
// letters rows 2..6); rows 7..8 hang below it (g, j, p, q, y, the comma's tail).
// Any other byte gets a hollow box, so a byte the font lacks is seen, not lost.
#pragma once

#include <array>
#include <cstdint>

namespace artseg::app {

inline constexpr int kGlyphWidth_px = 5;
inline constexpr int kGlyphHeight_px = 9;
inline constexpr int kGlyphAscent_px = 7;  // rows above the baseline
inline constexpr int kCellWidth_px = 6;    // the advance from one character to the next
inline constexpr int kCellHeight_px = 10;
inline constexpr unsigned char kFirstPrintable = 32;  // ' '
inline constexpr unsigned char kLastPrintable = 126;  // '~'

// Row r of a glyph, top first; bit (kGlyphWidth_px - 1 - c) is column c (so a
// binary literal reads as the row looks: 0b10001 is "#...#").
using GlyphRows = std::array<uint8_t, kGlyphHeight_px>;

// The glyph of a byte: its own for printable ASCII, else the hollow box.
const GlyphRows& glyph(unsigned char byte);
const GlyphRows& unknown_glyph();

}  // namespace artseg::app
