#include "app/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

#include "app/glyphs.hpp"

namespace artseg::app {
namespace {

// Each shape is scanned row by row over a candidate span, computed in double
// and widened by this much (in pixels) on either side, and every candidate
// pixel is then decided by the exact integer test: the rounding of the span
// (well under 1e-6 px at the coordinate limit) can only add candidates.
constexpr double kSpanMargin_px = 1.0;

bool drawable(const io::ColorImage& image) {
  return image.width > 0 && image.height > 0 && image.width <= kCoordinateLimit_px &&
         image.height <= kCoordinateLimit_px &&
         image.rgb.size() == 3 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
}

bool in_domain(int value) { return value >= -kCoordinateLimit_px && value <= kCoordinateLimit_px; }
bool in_domain(PixelPoint p) { return in_domain(p.u_px) && in_domain(p.v_px); }

void put(io::ColorImage& image, int64_t u, int64_t v, const Rgb& rgb) {
  const size_t k = 3 * (static_cast<size_t>(v) * static_cast<size_t>(image.width) + static_cast<size_t>(u));
  image.rgb[k] = rgb[0];
  image.rgb[k + 1] = rgb[1];
  image.rgb[k + 2] = rgb[2];
}

// Inclusive pixel range; empty when first > last.
struct Span {
  int64_t first = 0;
  int64_t last = -1;
};

// The pixels [0, size) whose centre lies in the real interval [lo, hi].
Span pixels_within(double lo, double hi, int size) {
  const double top = static_cast<double>(size - 1);
  if (!(lo <= hi) || hi < 0.0 || lo > top) return {};
  return {static_cast<int64_t>(std::ceil(std::max(lo, 0.0))), static_cast<int64_t>(std::floor(std::min(hi, top)))};
}

// The integers of [lo, hi] within [0, size).
Span clamped(int64_t lo, int64_t hi, int size) { return {std::max<int64_t>(lo, 0), std::min<int64_t>(hi, size - 1)}; }

// 4 * (x^2 + y^2) <= t^2: (x, y) within t / 2 of the origin.
bool within_half(int64_t x, int64_t y, int64_t thickness) {
  if (x > thickness || x < -thickness || y > thickness || y < -thickness) return false;
  return 4 * (x * x + y * y) <= thickness * thickness;
}

// a * b exactly, as two 64-bit halves (portable: no 128-bit type).
struct Wide {
  uint64_t high;
  uint64_t low;
};

Wide multiply_wide(uint64_t a, uint64_t b) {
  constexpr uint64_t kLow32 = 0xFFFFFFFFu;
  const uint64_t a0 = a & kLow32, a1 = a >> 32, b0 = b & kLow32, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t middle = (p00 >> 32) + (p01 & kLow32) + (p10 & kLow32);  // < 3 * 2^32: no carry lost
  return {p11 + (p01 >> 32) + (p10 >> 32) + (middle >> 32), (middle << 32) | (p00 & kLow32)};
}

bool at_most(Wide x, Wide y) { return x.high < y.high || (x.high == y.high && x.low <= y.low); }

// floor(thickness * sqrt(length2)): the double estimate, corrected by exact squares.
uint64_t floor_scaled_root(int64_t thickness, int64_t length2) {
  const Wide target = multiply_wide(static_cast<uint64_t>(thickness * thickness), static_cast<uint64_t>(length2));
  auto root =
      static_cast<uint64_t>(std::floor(static_cast<double>(thickness) * std::sqrt(static_cast<double>(length2))));
  while (root > 0 && !at_most(multiply_wide(root, root), target)) --root;
  while (at_most(multiply_wide(root + 1, root + 1), target)) ++root;
  return root;
}

// The segment from A to B swept by a disc of diameter `thickness`.
// Coordinates within kCoordinateLimit_px and pixels in an image no larger
// keep every product below 2^62 and every sum below 2^63.
class Capsule {
 public:
  Capsule(PixelPoint from, PixelPoint to, int thickness)
      : ax_(from.u_px),
        ay_(from.v_px),
        bx_(to.u_px),
        by_(to.v_px),
        dx_(bx_ - ax_),
        dy_(by_ - ay_),
        length2_(dx_ * dx_ + dy_ * dy_),
        thickness_(thickness),
        band_(floor_scaled_root(thickness_, length2_)) {}

  bool covers(int64_t u, int64_t v) const {
    const int64_t wx = u - ax_, wy = v - ay_;
    const int64_t along = wx * dx_ + wy * dy_;
    if (along <= 0) return within_half(wx, wy, thickness_);  // A's cap (and a zero-length segment)
    if (along >= length2_) return within_half(u - bx_, v - by_, thickness_);
    // Beside the segment: distance |cross| / |B - A| <= t / 2, i.e. the integer
    // 2 |cross| at most t |B - A|, at most its floor.
    const int64_t cross = wx * dy_ - wy * dx_;
    const uint64_t twice = 2 * static_cast<uint64_t>(cross < 0 ? -cross : cross);
    return twice <= band_;
  }

  // Candidates of row v: the pixels within t / 2 + margin, along the row, of
  // the part of the segment within t / 2 + margin of the row.
  Span candidates(int64_t v, int width) const {
    const double reach = 0.5 * static_cast<double>(thickness_) + kSpanMargin_px;
    double s0 = 0.0, s1 = 1.0;  // the segment's parameters near the row
    if (dy_ != 0) {
      const double sa = (static_cast<double>(v - ay_) - reach) / static_cast<double>(dy_);
      const double sb = (static_cast<double>(v - ay_) + reach) / static_cast<double>(dy_);
      s0 = std::max(0.0, std::min(sa, sb));
      s1 = std::min(1.0, std::max(sa, sb));
    }
    if (s0 > s1) return {};
    const double u0 = static_cast<double>(ax_) + s0 * static_cast<double>(dx_);
    const double u1 = static_cast<double>(ax_) + s1 * static_cast<double>(dx_);
    return pixels_within(std::min(u0, u1) - reach, std::max(u0, u1) + reach, width);
  }

  // A covered pixel's row is within t / 2 of the segment's rows, so within
  // floor(t / 2) of them.
  Span rows(int height) const {
    const int64_t half = thickness_ / 2;
    return clamped(std::min(ay_, by_) - half, std::max(ay_, by_) + half, height);
  }

 private:
  int64_t ax_, ay_, bx_, by_, dx_, dy_;
  int64_t length2_;
  int64_t thickness_;
  uint64_t band_;
};

// |d - radius| <= t / 2 as 2 radius - t <= 2 d <= 2 radius + t, squared.
class Ring {
 public:
  Ring(PixelPoint centre, int radius, int thickness)
      : cx_(centre.u_px),
        cy_(centre.v_px),
        reach_(int64_t{radius} + thickness),
        outer_(2 * int64_t{radius} + thickness),
        inner_(2 * int64_t{radius} - thickness) {}

  bool covers(int64_t u, int64_t v) const {
    const int64_t du = u - cx_, dv = v - cy_;
    if (du > reach_ || du < -reach_ || dv > reach_ || dv < -reach_) return false;
    // (2 d)^2 < 2^64: |du|, |dv| <= 2^30 + 255.
    const uint64_t twice_d2 = 4 * (static_cast<uint64_t>(du * du) + static_cast<uint64_t>(dv * dv));
    if (twice_d2 > static_cast<uint64_t>(outer_ * outer_)) return false;
    return inner_ <= 0 || twice_d2 >= static_cast<uint64_t>(inner_ * inner_);
  }

  // Candidates of row v: left and right of the hole (one span where the row
  // misses the hole), from exact squares so that no cancellation widens them.
  std::array<Span, 2> candidates(int64_t v, int width) const {
    const int64_t twice_dv = 2 * (v - cy_);
    const int64_t outer4 = outer_ * outer_ - twice_dv * twice_dv;  // (2 * half-width)^2
    if (outer4 < 0) return {};
    const double centre = static_cast<double>(cx_);
    const double outer_half = 0.5 * std::sqrt(static_cast<double>(outer4)) + kSpanMargin_px;
    const int64_t inner4 = inner_ > 0 ? inner_ * inner_ - twice_dv * twice_dv : -1;
    const double inner_half = inner4 > 0 ? 0.5 * std::sqrt(static_cast<double>(inner4)) - kSpanMargin_px : -1.0;
    if (inner_half < 0.0) return {pixels_within(centre - outer_half, centre + outer_half, width), Span{}};
    return {pixels_within(centre - outer_half, centre - inner_half, width),
            pixels_within(centre + inner_half, centre + outer_half, width)};
  }

  Span rows(int height) const { return clamped(cy_ - reach_, cy_ + reach_, height); }

 private:
  int64_t cx_, cy_;
  int64_t reach_;  // beyond this in u or v no pixel is covered
  int64_t outer_, inner_;
};

template <class Shape>
void fill_row(io::ColorImage& image, const Shape& shape, int64_t v, Span span, const Rgb& rgb) {
  for (int64_t u = span.first; u <= span.last; ++u) {
    if (shape.covers(u, v)) put(image, u, v, rgb);
  }
}

int clamp_to_domain(double value) {
  const double limit = kCoordinateLimit_px;
  return static_cast<int>(std::lround(std::clamp(value, -limit, limit)));
}

// The far end of an arrowhead stroke: from the tip, `length` along the
// direction (back_x, back_y) turned by 45 degrees one way (side = +1) or the other.
PixelPoint stroke_end(PixelPoint tip, double back_x, double back_y, double length, double side) {
  const double half_root2 = std::sqrt(0.5);  // cos 45 = sin 45
  const double x = half_root2 * (back_x - side * back_y);
  const double y = half_root2 * (side * back_x + back_y);
  return {clamp_to_domain(tip.u_px + length * x), clamp_to_domain(tip.v_px + length * y)};
}

void fill_block(io::ColorImage& image, int64_t u0, int64_t v0, int64_t size, const Rgb& rgb) {
  const Span columns = clamped(u0, u0 + size - 1, image.width);
  const Span rows = clamped(v0, v0 + size - 1, image.height);
  for (int64_t v = rows.first; v <= rows.last; ++v) {
    for (int64_t u = columns.first; u <= columns.last; ++u) put(image, u, v, rgb);
  }
}

}  // namespace

void draw_line(io::ColorImage& image, PixelPoint from, PixelPoint to, int thickness_px, const Rgb& rgb) {
  if (!drawable(image) || thickness_px < 1 || !in_domain(from) || !in_domain(to)) return;
  const Capsule capsule(from, to, std::min(thickness_px, kMaxThickness_px));
  const Span rows = capsule.rows(image.height);
  for (int64_t v = rows.first; v <= rows.last; ++v) {
    fill_row(image, capsule, v, capsule.candidates(v, image.width), rgb);
  }
}

void draw_arrowed_line(io::ColorImage& image, PixelPoint from, PixelPoint to, int thickness_px, double tip_fraction,
                       const Rgb& rgb) {
  draw_line(image, from, to, thickness_px, rgb);
  if (!in_domain(from) || !in_domain(to) || !(tip_fraction > 0.0) || !std::isfinite(tip_fraction)) return;
  const double dx = static_cast<double>(from.u_px) - to.u_px;
  const double dy = static_cast<double>(from.v_px) - to.v_px;
  const double length = std::hypot(dx, dy);
  if (!(length > 0.0)) return;
  const double tip_length = tip_fraction * length;
  if (!std::isfinite(tip_length)) return;  // (an infinite tip on a diagonal would make NaN ends)
  for (const double side : {1.0, -1.0}) {
    draw_line(image, to, stroke_end(to, dx / length, dy / length, tip_length, side), thickness_px, rgb);
  }
}

void draw_circle(io::ColorImage& image, PixelPoint centre, int radius_px, int thickness_px, const Rgb& rgb) {
  if (!drawable(image) || thickness_px < 1 || radius_px < 0 || radius_px > kCoordinateLimit_px || !in_domain(centre)) {
    return;
  }
  const Ring ring(centre, radius_px, std::min(thickness_px, kMaxThickness_px));
  const Span rows = ring.rows(image.height);
  for (int64_t v = rows.first; v <= rows.last; ++v) {
    for (const Span& span : ring.candidates(v, image.width)) fill_row(image, ring, v, span, rgb);
  }
}

void draw_text(io::ColorImage& image, PixelPoint baseline_left, std::string_view text, int scale, const Rgb& rgb) {
  if (!drawable(image) || scale < 1) return;
  const int64_t s = std::min(scale, kMaxTextScale);
  const int64_t top = int64_t{baseline_left.v_px} - kGlyphAscent_px * s;
  if (top >= image.height || top + kGlyphHeight_px * s <= 0) return;  // the whole line is above or below
  int64_t left = baseline_left.u_px;
  for (const char byte : text) {
    if (left >= image.width) break;  // this cell and all after it are right of the image
    if (left + kGlyphWidth_px * s > 0) {
      const GlyphRows& rows = glyph(static_cast<unsigned char>(byte));
      for (int r = 0; r < kGlyphHeight_px; ++r) {
        for (int c = 0; c < kGlyphWidth_px; ++c) {
          if (((rows[static_cast<size_t>(r)] >> (kGlyphWidth_px - 1 - c)) & 1) != 0) {
            fill_block(image, left + c * s, top + r * s, s, rgb);
          }
        }
      }
    }
    left += kCellWidth_px * s;
  }
}

}  // namespace artseg::app
