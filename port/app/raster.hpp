// Drawing on an io::ColorImage for the overlay pictures, without an image
// library: thick segments, arrows, rings and text (the glyphs.hpp font).
//
// Pixel (u, v) is column u, row v, and its centre is the point (u, v): a shape
// colours exactly the pixels whose centre it covers, decided in integer
// arithmetic, so a rule stated below is the drawn set with no rounding either way.
// Every primitive clips to the image and does nothing on an image without
// pixels or whose rgb is not 3 * width * height bytes. The work is bounded by
// the image's rows and the pixels drawn, however far outside the image a shape
// lies: no loop walks the invisible part. No allocation.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "io/recording.hpp"

namespace artseg::app {

using Rgb = std::array<uint8_t, 3>;

struct PixelPoint {
  int u_px = 0;  // column
  int v_px = 0;  // row
};

// Coordinates (and the image's width and height) within this bound keep every
// product of the exact tests inside 64 bits; a shape with a coordinate or a
// radius beyond it is not drawn (a picture shows nothing a billion pixels away).
inline constexpr int kCoordinateLimit_px = (1 << 30) - 1;
// Thicker strokes are drawn at this thickness.
inline constexpr int kMaxThickness_px = 255;
// Larger text scales are drawn at this scale.
inline constexpr int kMaxTextScale = 16;

// The capsule: every pixel whose centre is within thickness_px / 2 of the
// segment from `from` to `to` (a zero-length segment: a disc). Thickness 1
// gives an 8-connected line with one or two pixels in each column (each row for
// a steep line): two where the centres on both sides are within 1/2 of it.
// Nothing for a thickness below 1.
void draw_line(io::ColorImage& image, PixelPoint from, PixelPoint to, int thickness_px, const Rgb& rgb);

// The line plus the two strokes of an arrowhead at `to`: each tip_fraction of
// the line's length long, at +45 and -45 degrees from the direction back to
// `from`, its far end rounded to the nearest pixel centre (and clamped into
// kCoordinateLimit_px). No strokes when tip_fraction is not above 0 or the line
// has no length.
void draw_arrowed_line(io::ColorImage& image, PixelPoint from, PixelPoint to, int thickness_px, double tip_fraction,
                       const Rgb& rgb);

// The ring: every pixel whose centre's distance d to `centre` has
// |d - radius_px| <= thickness_px / 2 (a disc when radius_px <= thickness_px / 2).
// Nothing for a negative radius or a thickness below 1.
void draw_circle(io::ColorImage& image, PixelPoint centre, int radius_px, int thickness_px, const Rgb& rgb);

// Text in the glyphs.hpp font, one byte per kCellWidth_px * scale wide cell
// (no UTF-8 decoding), each font pixel a scale x scale block. `baseline_left`
// is the left end of the baseline: character k's glyph column c, row r covers
// the columns baseline_left.u_px + (k * kCellWidth_px + c) * scale + [0, scale)
// and the rows baseline_left.v_px + (r - kGlyphAscent_px) * scale + [0, scale).
// Nothing for a scale below 1.
void draw_text(io::ColorImage& image, PixelPoint baseline_left, std::string_view text, int scale, const Rgb& rgb);

}  // namespace artseg::app
