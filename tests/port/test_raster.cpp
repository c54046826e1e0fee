// The overlay's raster (app/raster.hpp) and font (app/glyphs.hpp) against
// brute-force oracles that test every pixel of the image by the stated rule:
// capsules on small images and with endpoints a billion pixels away, rings,
// arrowheads, and text cells, clipping and glyph shapes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/glyphs.hpp"
#include "app/raster.hpp"
#include "support/random.hpp"

namespace app = artseg::app;
namespace io = artseg::io;
using app::PixelPoint;

namespace {

constexpr app::Rgb kBackground = {7, 7, 7};
const double kEighthTurn_rad = std::atan(1.0);  // 45 degrees
constexpr app::Rgb kInk = {200, 100, 50};

// Exactly 3 * width * height bytes (no spare capacity for a stray write to hide in).
io::ColorImage blank(int width, int height) {
  io::ColorImage image{width, height,
                       std::vector<uint8_t>(3 * static_cast<size_t>(width) * static_cast<size_t>(height))};
  for (size_t k = 0; k < image.rgb.size(); ++k) image.rgb[k] = kBackground[k % 3];
  return image;
}

// Which pixels differ from the background; any other colour than the ink fails.
std::vector<bool> inked(const io::ColorImage& image) {
  std::vector<bool> on(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (size_t k = 0; k < on.size(); ++k) {
    const app::Rgb rgb = {image.rgb[3 * k], image.rgb[3 * k + 1], image.rgb[3 * k + 2]};
    if (rgb != kBackground) REQUIRE(rgb == kInk);
    on[k] = rgb == kInk;
  }
  return on;
}

template <class Rule>
std::vector<bool> brute_force(int width, int height, Rule rule) {
  std::vector<bool> on(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) on[static_cast<size_t>(v * width + u)] = rule(int64_t{u}, int64_t{v});
  }
  return on;
}

size_t count(const std::vector<bool>& on) {
  size_t n = 0;
  for (bool b : on) n += b ? 1u : 0u;
  return n;
}

// The textbook rule, exact for small coordinates: the squared distance from
// (u, v) to the segment (to A, to B, or cross^2 / |AB|^2 to the foot of the
// perpendicular) at most t^2 / 4.
bool capsule_oracle(PixelPoint a, PixelPoint b, int t, int64_t u, int64_t v) {
  const int64_t dx = b.u_px - a.u_px, dy = b.v_px - a.v_px, wx = u - a.u_px, wy = v - a.v_px;
  const int64_t along = wx * dx + wy * dy, length2 = dx * dx + dy * dy;
  int64_t numerator = 0, denominator = 1;
  if (along <= 0) {
    numerator = wx * wx + wy * wy;
  } else if (along >= length2) {
    numerator = (u - b.u_px) * (u - b.u_px) + (v - b.v_px) * (v - b.v_px);
  } else {
    const int64_t cross = wx * dy - wy * dx;
    numerator = cross * cross;
    denominator = length2;
  }
  return 4 * numerator <= int64_t{t} * t * denominator;
}

// Within t / 2 of the whole line through p0 with the small direction (a, b).
bool line_oracle(PixelPoint p0, int64_t a, int64_t b, int t, int64_t u, int64_t v) {
  const int64_t cross = (u - p0.u_px) * b - (v - p0.v_px) * a;
  return 4 * cross * cross <= int64_t{t} * t * (a * a + b * b);
}

std::vector<bool> drawn_line(int width, int height, PixelPoint from, PixelPoint to, int t) {
  io::ColorImage image = blank(width, height);
  app::draw_line(image, from, to, t, kInk);
  return inked(image);
}

// The pixels of one glyph drawn alone at `origin` with `scale` on a large image.
constexpr int kTextW = 40;
constexpr int kTextH = 40;
constexpr PixelPoint kTextOrigin = {4, 24};

std::vector<bool> drawn_text(const std::string& text, int scale, PixelPoint origin = kTextOrigin, int width = kTextW,
                             int height = kTextH) {
  io::ColorImage image = blank(width, height);
  app::draw_text(image, origin, text, scale, kInk);
  return inked(image);
}

}  // namespace

TEST_CASE("raster line: exactly the pixels within t/2 of the segment, against every pixel of the image") {
  constexpr int kW = 37, kH = 29;  // odd sizes; endpoints up to 15 px outside
  std::mt19937_64 rng(20240611);
  const artseg::test::UniformInt<int> u_of(-15, kW + 15), v_of(-15, kH + 15), thickness_of(1, 7);
  std::vector<std::array<int, 5>> cases = {
      {5, 5, 5, 5, 1},       {5, 5, 5, 5, 2},     {5, 5, 5, 5, 7},     // zero length: a disc
      {2, 10, 30, 10, 2},    {10, 2, 10, 25, 3},  {0, 0, 36, 28, 1},   // axis-aligned rows at exactly t/2
      {4, 4, 7, 8, 2},       {4, 4, 10, 12, 2},   {30, 3, 18, 19, 4},  // 3-4-5: pixels at distance exactly 1 and 2
      {-20, -20, -5, -5, 7}, {50, 40, 60, 45, 3},                      // wholly outside
      {-10, 14, 50, 14, 1},  {18, -10, 18, 40, 4}};                    // across the whole image
  for (int k = 0; k < 400; ++k) {
    const int u0 = u_of(rng), v0 = v_of(rng), u1 = u_of(rng), v1 = v_of(rng), t = thickness_of(rng);
    cases.push_back({u0, v0, u1, v1, t});
  }
  for (const auto& [u0, v0, u1, v1, t] : cases) {
    const PixelPoint a{u0, v0}, b{u1, v1};
    INFO("(" << u0 << ", " << v0 << ") -> (" << u1 << ", " << v1 << "), thickness " << t);
    const std::vector<bool> expected =
        brute_force(kW, kH, [&](int64_t u, int64_t v) { return capsule_oracle(a, b, t, u, v); });
    CHECK(drawn_line(kW, kH, a, b, t) == expected);
    CHECK(drawn_line(kW, kH, b, a, t) == expected);  // direction does not matter
  }
}

TEST_CASE("raster line: known pixel counts (a thick horizontal row, a disc, a 3-4-5 tie)") {
  // Thickness 2 about row 10 from u = 2 to 30: rows 9..11 (distance 1 = t/2
  // included), plus the caps' pixels at distance 1 beyond the ends.
  CHECK(count(drawn_line(40, 20, {2, 10}, {30, 10}, 2)) == 3u * 29u + 2u);
  CHECK(count(drawn_line(40, 20, {2, 10}, {30, 10}, 1)) == 29u);  // thickness 1: the row itself
  CHECK(count(drawn_line(40, 20, {20, 10}, {20, 10}, 2)) == 5u);  // a disc of radius 1: a plus
  CHECK(count(drawn_line(40, 20, {20, 10}, {20, 10}, 3)) == 9u);  // radius 1.5: the 3x3 block
  // (0, 0) -> (3, 4): the pixel (2, 1) is exactly 1 from the segment (4 * 2 - 3 * 1 = 5 = |AB|).
  const std::vector<bool> tie = drawn_line(10, 10, {0, 0}, {3, 4}, 2);
  CHECK(tie[1 * 10 + 2]);
  CHECK_FALSE(drawn_line(10, 10, {0, 0}, {3, 4}, 1)[1 * 10 + 2]);
}

TEST_CASE("raster line: thickness 1 is 8-connected, one or two pixels a column (a row when steep)") {
  constexpr int kW = 60, kH = 50;
  std::mt19937_64 rng(77);
  const artseg::test::UniformInt<int> u_of(0, kW - 1), v_of(0, kH - 1);
  for (int k = 0; k < 200; ++k) {
    const PixelPoint a{u_of(rng), v_of(rng)}, b{u_of(rng), v_of(rng)};
    INFO("(" << a.u_px << ", " << a.v_px << ") -> (" << b.u_px << ", " << b.v_px << ")");
    const std::vector<bool> on = drawn_line(kW, kH, a, b, 1);
    const auto at = [&](int u, int v) { return on[static_cast<size_t>(v * kW + u)]; };
    REQUIRE(at(a.u_px, a.v_px));
    REQUIRE(at(b.u_px, b.v_px));
    const bool steep = std::abs(b.v_px - a.v_px) > std::abs(b.u_px - a.u_px);
    const int lo = steep ? std::min(a.v_px, b.v_px) : std::min(a.u_px, b.u_px);
    const int hi = steep ? std::max(a.v_px, b.v_px) : std::max(a.u_px, b.u_px);
    for (int m = 0; m < (steep ? kH : kW); ++m) {
      int n = 0;
      for (int j = 0; j < (steep ? kW : kH); ++j) n += (steep ? at(j, m) : at(m, j)) ? 1 : 0;
      if (m < lo || m > hi) {
        CHECK(n == 0);
      } else {
        CHECK((n == 1 || n == 2));
      }
    }
    // Flood from A through 8-neighbours reaches every drawn pixel.
    std::vector<bool> seen(on.size());
    std::vector<std::pair<int, int>> stack = {{a.u_px, a.v_px}};
    seen[static_cast<size_t>(a.v_px * kW + a.u_px)] = true;
    size_t reached = 0;
    while (!stack.empty()) {
      const auto [u, v] = stack.back();
      stack.pop_back();
      ++reached;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nv < 0 || nu >= kW || nv >= kH || !at(nu, nv)) continue;
          if (seen[static_cast<size_t>(nv * kW + nu)]) continue;
          seen[static_cast<size_t>(nv * kW + nu)] = true;
          stack.push_back({nu, nv});
        }
      }
    }
    CHECK(reached == count(on));
  }
}

TEST_CASE("raster line: endpoints a billion pixels away draw exactly the visible part of the capsule") {
  // Segments on the line through p0 with a small direction (a, b), their ends
  // about 1e9 px away: the oracle measures the distance to the line with small
  // numbers; the raster, from the far ends. Without clipping, walking such a
  // segment would take minutes; the row scan is bounded by the image.
  constexpr int kW = 41, kH = 33;
  const std::vector<std::array<int, 2>> directions = {{1, 0}, {0, 1}, {1, 1}, {3, 4}, {7, -2}, {-5, 13}, {1000, 999}};
  const std::vector<PixelPoint> anchors = {{20, 16}, {0, 0}, {-3, 40}, {45, 10}, {-60, -60}};
  for (const auto& [a, b] : directions) {
    for (const PixelPoint& p0 : anchors) {
      for (const int t : {1, 2, 3, 6}) {
        const int64_t k = 1'000'000'000 / std::max(std::abs(a), std::abs(b));
        const PixelPoint far_back{static_cast<int>(p0.u_px - k * a), static_cast<int>(p0.v_px - k * b)};
        const PixelPoint far_ahead{static_cast<int>(p0.u_px + k * a), static_cast<int>(p0.v_px + k * b)};
        INFO("through (" << p0.u_px << ", " << p0.v_px << ") along (" << a << ", " << b << "), thickness " << t);
        const std::vector<bool> whole_line =
            brute_force(kW, kH, [&](int64_t u, int64_t v) { return line_oracle(p0, a, b, t, u, v); });
        CHECK(drawn_line(kW, kH, far_back, far_ahead, t) == whole_line);
        // One end at p0, the other far: the half-line from p0 with p0's cap.
        const std::vector<bool> half_line = brute_force(kW, kH, [&](int64_t u, int64_t v) {
          const int64_t along = (u - p0.u_px) * a + (v - p0.v_px) * b;
          if (along > 0) return line_oracle(p0, a, b, t, u, v);
          return 4 * ((u - p0.u_px) * (u - p0.u_px) + (v - p0.v_px) * (v - p0.v_px)) <= int64_t{t} * t;
        });
        CHECK(drawn_line(kW, kH, p0, far_ahead, t) == half_line);
      }
    }
  }
  // At the coordinate limit itself the products are largest: still exact.
  const int limit = app::kCoordinateLimit_px;
  const std::vector<bool> diagonal = brute_force(kW, kH, [&](int64_t u, int64_t v) {
    return line_oracle({0, 0}, 1, 1, 2, u, v);
  });
  CHECK(drawn_line(kW, kH, {-limit, -limit}, {limit, limit}, 2) == diagonal);
  const std::vector<bool> row = brute_force(kW, kH, [&](int64_t, int64_t v) { return std::abs(v - 5) <= 1; });
  CHECK(drawn_line(kW, kH, {-limit, 5}, {limit, 5}, 3) == row);
  CHECK(count(drawn_line(kW, kH, {-limit, -limit}, {-limit, limit}, 255)) == 0u);  // the limit's column: far away
}

TEST_CASE("raster: nothing drawn for coordinates beyond the limit, bad sizes, empty or inconsistent images") {
  constexpr int kW = 20, kH = 10;
  const int beyond = app::kCoordinateLimit_px + 1;
  CHECK(count(drawn_line(kW, kH, {INT_MIN, 5}, {INT_MAX, 5}, 2)) == 0u);
  CHECK(count(drawn_line(kW, kH, {-beyond, 5}, {10, 5}, 2)) == 0u);
  CHECK(count(drawn_line(kW, kH, {0, 5}, {19, 5}, 0)) == 0u);
  CHECK(count(drawn_line(kW, kH, {0, 5}, {19, 5}, INT_MIN)) == 0u);
  // A huge thickness is drawn at kMaxThickness_px: the whole small image.
  CHECK(count(drawn_line(kW, kH, {0, 5}, {19, 5}, INT_MAX)) == size_t{kW * kH});
  io::ColorImage image = blank(kW, kH);
  app::draw_circle(image, {10, 5}, INT_MAX, 2, kInk);
  app::draw_circle(image, {10, 5}, -1, 2, kInk);
  app::draw_circle(image, {10, 5}, 3, 0, kInk);
  app::draw_circle(image, {INT_MIN, INT_MAX}, 3, 2, kInk);
  app::draw_arrowed_line(image, {INT_MIN, 5}, {10, 5}, 2, 0.15, kInk);
  app::draw_text(image, {2, 8}, "abc", 0, kInk);
  app::draw_text(image, {INT_MAX, INT_MIN}, "abc", 16, kInk);
  app::draw_text(image, {INT_MIN, INT_MAX}, "abc", INT_MAX, kInk);
  CHECK(count(inked(image)) == 0u);
  for (io::ColorImage bad :
       {io::ColorImage{0, 0, {}}, io::ColorImage{0, 5, {}}, io::ColorImage{5, 0, {}}, io::ColorImage{-3, -4, {}},
        io::ColorImage{4, 4, std::vector<uint8_t>(47, 7)}, io::ColorImage{4, 4, std::vector<uint8_t>(49, 7)}}) {
    const std::vector<uint8_t> before = bad.rgb;
    app::draw_line(bad, {0, 0}, {3, 3}, 3, kInk);
    app::draw_arrowed_line(bad, {0, 0}, {3, 3}, 3, 0.5, kInk);
    app::draw_circle(bad, {1, 1}, 1, 2, kInk);
    app::draw_text(bad, {0, 7}, "x", 1, kInk);
    CHECK(bad.rgb == before);
  }
}

TEST_CASE("raster circle: exactly the ring |d - r| <= t/2, against every pixel of the image") {
  constexpr int kW = 31, kH = 27;
  for (const PixelPoint centre : {PixelPoint{15, 13}, PixelPoint{0, 0}, PixelPoint{30, 5}, PixelPoint{-4, 13},
                                  PixelPoint{15, 35}, PixelPoint{-40, -40}}) {
    for (int r = 0; r <= 14; ++r) {
      for (int t = 1; t <= 6; ++t) {
        INFO("centre (" << centre.u_px << ", " << centre.v_px << "), radius " << r << ", thickness " << t);
        // In double: d is exact where it can equal r +- t/2 (a whole d, so d^2 a
        // perfect square, whose root IEEE sqrt gives exactly).
        const std::vector<bool> expected = brute_force(kW, kH, [&](int64_t u, int64_t v) {
          const double d = std::sqrt(
              static_cast<double>((u - centre.u_px) * (u - centre.u_px) + (v - centre.v_px) * (v - centre.v_px)));
          return std::abs(d - r) <= 0.5 * t;
        });
        io::ColorImage image = blank(kW, kH);
        app::draw_circle(image, centre, r, t, kInk);
        CHECK(inked(image) == expected);
      }
    }
  }
  // The overlay's hand marker: radius 5, thickness 2 about (15, 40) covers (10, 40).
  io::ColorImage marker = blank(64, 48);
  app::draw_circle(marker, {15, 40}, 5, 2, kInk);
  CHECK(inked(marker)[40 * 64 + 10]);
  CHECK_FALSE(inked(marker)[40 * 64 + 15]);  // the centre stays open
}

TEST_CASE("raster circle: a ring a billion pixels across is exact where it crosses the image") {
  constexpr int kW = 30, kH = 20;
  // Centre far to the left; the ring passes through column ~10 of the image.
  const PixelPoint centre{-1'000'000'000, 7};
  const int r = 1'000'000'010;
  for (const int t : {1, 2, 5}) {
    INFO("thickness " << t);
    const std::vector<bool> expected = brute_force(kW, kH, [&](int64_t u, int64_t v) {
      // 2r - t <= 2d <= 2r + t, squared, in unsigned 64 bits (4 d^2 < 2^63 here).
      const uint64_t du = static_cast<uint64_t>(u - centre.u_px), dv = static_cast<uint64_t>(std::abs(v - centre.v_px));
      const uint64_t twice_d2 = 4 * (du * du + dv * dv);
      const auto outer = static_cast<uint64_t>(2 * int64_t{r} + t), inner = static_cast<uint64_t>(2 * int64_t{r} - t);
      return inner * inner <= twice_d2 && twice_d2 <= outer * outer;
    });
    REQUIRE(count(expected) > 0u);
    io::ColorImage image = blank(kW, kH);
    app::draw_circle(image, centre, r, t, kInk);
    CHECK(inked(image) == expected);
  }
}

TEST_CASE("raster arrow: the line plus two strokes of tip_fraction x length at +-45 degrees from the way back") {
  constexpr int kW = 80, kH = 70;
  const std::vector<std::array<int, 4>> arrows = {{10, 20, 50, 20}, {60, 60, 20, 10}, {5, 60, 40, 5}, {30, 30, 31, 45}};
  for (const auto& [u0, v0, u1, v1] : arrows) {
    for (const double fraction : {0.15, 0.4}) {
      INFO("(" << u0 << ", " << v0 << ") -> (" << u1 << ", " << v1 << "), tip " << fraction);
      // The strokes' ends by angle: the way back from the tip turned by +-45 degrees.
      const double back = std::atan2(v0 - v1, u0 - u1);
      const double tip = fraction * std::hypot(u1 - u0, v1 - v0);
      io::ColorImage expected = blank(kW, kH);
      app::draw_line(expected, {u0, v0}, {u1, v1}, 2, kInk);
      for (const double turn : {kEighthTurn_rad, -kEighthTurn_rad}) {
        const PixelPoint end{static_cast<int>(std::lround(u1 + tip * std::cos(back + turn))),
                             static_cast<int>(std::lround(v1 + tip * std::sin(back + turn)))};
        app::draw_line(expected, {u1, v1}, end, 2, kInk);
      }
      io::ColorImage arrow = blank(kW, kH);
      app::draw_arrowed_line(arrow, {u0, v0}, {u1, v1}, 2, fraction, kInk);
      CHECK(inked(arrow) == inked(expected));
    }
  }
  // 40 px right: tip 6 px, the strokes end at (50 - 4.24, 20 -+ 4.24) -> (46, 16) and (46, 24).
  io::ColorImage arrow = blank(kW, kH);
  app::draw_arrowed_line(arrow, {10, 20}, {50, 20}, 1, 0.15, kInk);
  const std::vector<bool> on = inked(arrow);
  CHECK(on[16 * kW + 46]);
  CHECK(on[24 * kW + 46]);
  CHECK_FALSE(on[16 * kW + 54]);      // nothing ahead of the tip
  CHECK(count(on) == 41u + 2u * 4u);  // the row, then 4 more pixels per diagonal stroke
  // No strokes without a length or a positive fraction: the plain line.
  for (const double fraction : {0.0, -0.2, std::nan("")}) {
    io::ColorImage plain = blank(kW, kH);
    app::draw_arrowed_line(plain, {10, 20}, {50, 20}, 2, fraction, kInk);
    CHECK(inked(plain) == drawn_line(kW, kH, {10, 20}, {50, 20}, 2));
  }
  io::ColorImage dot = blank(kW, kH);
  app::draw_arrowed_line(dot, {30, 30}, {30, 30}, 3, 0.15, kInk);
  CHECK(inked(dot) == drawn_line(kW, kH, {30, 30}, {30, 30}, 3));
}

TEST_CASE("text: each glyph is its bitmap, scaled, inside its cell; the space draws nothing") {
  for (const int scale : {1, 2, 3}) {
    for (int byte = 0; byte < 256; ++byte) {
      const std::string text(1, static_cast<char>(byte));
      const app::GlyphRows& rows = app::glyph(static_cast<unsigned char>(byte));
      INFO("byte " << byte << ", scale " << scale);
      const std::vector<bool> expected = brute_force(kTextW, kTextH, [&](int64_t u, int64_t v) {
        const int64_t left = kTextOrigin.u_px, top = kTextOrigin.v_px - app::kGlyphAscent_px * scale;
        if (u < left || v < top) return false;
        const int64_t c = (u - left) / scale, r = (v - top) / scale;
        if (c >= app::kGlyphWidth_px || r >= app::kGlyphHeight_px) return false;
        return ((rows[static_cast<size_t>(r)] >> (app::kGlyphWidth_px - 1 - c)) & 1) != 0;
      });
      CHECK(drawn_text(text, scale) == expected);
    }
  }
  CHECK(count(drawn_text(" ", 1)) == 0u);
  CHECK(count(drawn_text("    ", 3)) == 0u);
  CHECK(count(drawn_text("", 2)) == 0u);
  // Printable bytes other than the space all draw something.
  for (int byte = app::kFirstPrintable + 1; byte <= app::kLastPrintable; ++byte) {
    INFO("byte " << byte);
    CHECK(count(drawn_text(std::string(1, static_cast<char>(byte)), 1)) > 0u);
  }
}

TEST_CASE("text: character k in cell k, the same bitmap as drawn alone") {
  const std::string text = "frame 000012  state -0.231 rad";
  constexpr int kW = 200, kH = 12;
  const PixelPoint origin{3, 8};
  const std::vector<bool> line = drawn_text(text, 1, origin, kW, kH);
  std::vector<bool> from_cells(line.size());
  for (size_t k = 0; k < text.size(); ++k) {
    const PixelPoint cell{origin.u_px + static_cast<int>(k) * app::kCellWidth_px, origin.v_px};
    const std::vector<bool> alone = drawn_text(std::string(1, text[k]), 1, cell, kW, kH);
    for (size_t p = 0; p < line.size(); ++p) {
      if (!alone[p]) continue;
      CHECK_FALSE(from_cells[p]);  // cells do not overlap
      from_cells[p] = true;
    }
  }
  CHECK(line == from_cells);
}

TEST_CASE("text: the caption characters, and all printable ones, differ pairwise and from the unknown box") {
  const std::string caption_chars = "0123456789abcdefghijklmnopqrstuvwxyz.-";
  std::set<std::vector<bool>> seen;
  for (const char c : caption_chars) {
    INFO("'" << c << "'");
    CHECK(seen.insert(drawn_text(std::string(1, c), 1)).second);
  }
  std::set<app::GlyphRows> printable;
  for (int byte = app::kFirstPrintable; byte <= app::kLastPrintable; ++byte) {
    const app::GlyphRows& rows = app::glyph(static_cast<unsigned char>(byte));
    INFO("byte " << byte);
    CHECK(printable.insert(rows).second);
    CHECK(rows != app::unknown_glyph());
    // Glyphs stay in their 5 columns (no stray high bits).
    for (const uint8_t row : rows) CHECK(row < (1 << app::kGlyphWidth_px));
  }
  CHECK(printable.size() == 95u);
  for (const int byte : {0, 9, 31, 127, 128, 200, 255}) {
    INFO("byte " << byte);
    CHECK(app::glyph(static_cast<unsigned char>(byte)) == app::unknown_glyph());
  }
  // The box is a 5x7 outline standing on the baseline.
  const app::GlyphRows box = app::unknown_glyph();
  CHECK(box == app::GlyphRows{0b11111, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b11111, 0, 0});
  // Lowercase without descenders, digits and '.', '-' stand on the baseline: nothing in rows 7, 8.
  for (const char c : std::string("0123456789abcdefhiklmnorstuvwxz.-")) {
    INFO("'" << c << "'");
    const app::GlyphRows& rows = app::glyph(static_cast<unsigned char>(c));
    CHECK(rows[7] == 0);
    CHECK(rows[8] == 0);
  }
  for (const char c : std::string("gjpqy")) {
    INFO("'" << c << "'");
    CHECK(app::glyph(static_cast<unsigned char>(c))[7] != 0);  // descenders
  }
}

TEST_CASE("text: at and across the image's edges, exactly the visible part of the same text") {
  // The text drawn on a large image with a margin, cropped, equals the text
  // drawn straight onto the small image at the shifted origin (clipped, never
  // wrapped into the next row or written outside the buffer).
  constexpr int kW = 23, kH = 11, kMargin = 40;
  const std::string text = "Ag9.-~\x01";
  for (const int scale : {1, 2, 3}) {
    for (int v0 = -12; v0 <= kH + 20; v0 += 3) {
      for (int u0 = -60; u0 <= kW + 2; u0 += 5) {
        INFO("origin (" << u0 << ", " << v0 << "), scale " << scale);
        const std::vector<bool> big =
            drawn_text(text, scale, {u0 + kMargin, v0 + kMargin}, kW + 2 * kMargin + 60, kH + 2 * kMargin);
        std::vector<bool> cropped;
        for (int v = 0; v < kH; ++v) {
          for (int u = 0; u < kW; ++u) {
            cropped.push_back(big[static_cast<size_t>((v + kMargin) * (kW + 2 * kMargin + 60) + u + kMargin)]);
          }
        }
        CHECK(drawn_text(text, scale, {u0, v0}, kW, kH) == cropped);
      }
    }
  }
}
