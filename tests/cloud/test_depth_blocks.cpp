// DepthBlocks against brute force, and label_pixels with the blocks against
// the direct labels (label_with, no table, no blocks) on random scenes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "cloud/depth_blocks.hpp"
#include "cloud/depth_noise.hpp"
#include "cloud/depth_table.hpp"
#include "cloud/labels.hpp"
#include "support/random.hpp"

using artseg::Span;
using artseg::test::Uniform;
using artseg::test::UniformInt;
using namespace artseg::cloud;

namespace {

constexpr double kUnitM = 0.001;

struct Table {
  std::vector<float> storage = std::vector<float>(DepthTable::kEntries);
  DepthTable table;
  explicit Table(const LabelSettings& settings) {
    table.build(kUnitM, settings, Span<float>(storage.data(), storage.size()));
  }
};

// A background of a few tilted planes at steps, with holes, and a frame of
// it with rectangles moved nearer or farther (some by about the threshold).
struct Scene {
  int width = 0, height = 0;
  std::vector<uint16_t> background, frame;
  std::vector<uint8_t> person;

  Scene(int w, int h, std::mt19937_64& random) : width(w), height(h) {
    const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
    background.assign(pixels, 0);
    person.assign(pixels, 0);
    const int split = UniformInt<int>(0, w - 1)(random);
    const double base_left = Uniform<double>(0.5, 4.0)(random), base_right = Uniform<double>(0.5, 4.0)(random);
    const double tilt_u = Uniform<double>(-0.01, 0.01)(random), tilt_v = Uniform<double>(-0.01, 0.01)(random);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const double z = (u < split ? base_left : base_right) + tilt_u * u + tilt_v * v +
                         Uniform<double>(-0.004, 0.004)(random);
        const bool hole = UniformInt<int>(0, 19)(random) == 0;
        background[static_cast<size_t>(v * w + u)] =
            hole ? uint16_t{0} : static_cast<uint16_t>(std::clamp(std::lround(z / kUnitM), 0L, 65535L));
      }
    }
    frame = background;
    const int patches = UniformInt<int>(1, 6)(random);
    for (int p = 0; p < patches; ++p) {
      const int u0 = UniformInt<int>(0, w - 1)(random), v0 = UniformInt<int>(0, h - 1)(random);
      const int u1 = std::min(w - 1, u0 + UniformInt<int>(0, 40)(random));
      const int v1 = std::min(h - 1, v0 + UniformInt<int>(0, 40)(random));
      // Far moves (the common case the blocks rule out) and moves near the threshold.
      const bool near_threshold = UniformInt<int>(0, 1)(random) == 1;
      const double shift_m = (UniformInt<int>(0, 1)(random) == 1 ? 1.0 : -1.0) *
                             (near_threshold ? Uniform<double>(0.015, 0.06)(random) : Uniform<double>(0.1, 0.8)(random));
      for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
          const size_t k = static_cast<size_t>(v * w + u);
          const double z = std::max(0.0, background[k] * kUnitM + shift_m);
          frame[k] = static_cast<uint16_t>(std::clamp(std::lround(z / kUnitM), 0L, 65535L));
          if (UniformInt<int>(0, 29)(random) == 0) frame[k] = 0;
        }
      }
    }
    for (size_t k = 0; k < pixels; ++k) person[k] = UniformInt<int>(0, 199)(random) == 0 ? 1 : 0;
  }
  DepthView frame_view() const { return DepthView{frame.data(), width, height, static_cast<size_t>(width), kUnitM}; }
  DepthView background_view() const {
    return DepthView{background.data(), width, height, static_cast<size_t>(width), kUnitM};
  }
};

}  // namespace

TEST_CASE("depth blocks: every window's valid depths lie in its range; whole blocks give it exactly") {
  std::mt19937_64 random(71);
  const LabelSettings settings;
  const Table table(settings);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = UniformInt<int>(1, 90)(random), h = UniformInt<int>(1, 70)(random);
    const Scene scene(w, h, random);
    std::vector<DepthRange> storage(DepthBlocks::entries(w, h));
    DepthBlocks blocks;
    blocks.build(scene.background_view(), table.table, Span<DepthRange>(storage.data(), storage.size()));
    REQUIRE(blocks.covers(w, h));
    CHECK_FALSE(blocks.covers(w + 1, h));
    for (int k = 0; k < 300; ++k) {
      const int x0 = UniformInt<int>(0, w - 1)(random), y0 = UniformInt<int>(0, h - 1)(random);
      const int x1 = UniformInt<int>(x0, w - 1)(random), y1 = UniformInt<int>(y0, h - 1)(random);
      const DepthRange range = blocks.range_of(x0, y0, x1, y1);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const float z = table.table.metres(scene.background[static_cast<size_t>(y * w + x)]);
          if (z > 0.0f) REQUIRE((range.low_m <= z && z <= range.high_m));
        }
      }
      // The blocks' own pixels: the range is their min and max (or empty).
      const int bx0 = x0 / DepthBlocks::kBlockPx * DepthBlocks::kBlockPx;
      const int by0 = y0 / DepthBlocks::kBlockPx * DepthBlocks::kBlockPx;
      const int bx1 = std::min(w - 1, (x1 / DepthBlocks::kBlockPx + 1) * DepthBlocks::kBlockPx - 1);
      const int by1 = std::min(h - 1, (y1 / DepthBlocks::kBlockPx + 1) * DepthBlocks::kBlockPx - 1);
      float low = std::numeric_limits<float>::infinity(), high = -low;
      for (int y = by0; y <= by1; ++y) {
        for (int x = bx0; x <= bx1; ++x) {
          const float z = table.table.metres(scene.background[static_cast<size_t>(y * w + x)]);
          if (z > 0.0f) low = std::min(low, z), high = std::max(high, z);
        }
      }
      REQUIRE(range.low_m == low);
      REQUIRE(range.high_m == high);
    }
  }
  DepthBlocks unbuilt;
  CHECK_FALSE(unbuilt.covers(0, 0));
  CHECK(DepthBlocks::entries(0, 5) == 0);
  CHECK(DepthBlocks::entries(9, 8) == 2);
}

TEST_CASE("depth range: ruled out only when no depth within it passes the labels' float test") {
  std::mt19937_64 random(72);
  size_t ruled_out = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const float low = static_cast<float>(Uniform<double>(0.3, 4.5)(random));
    const float high = UniformInt<int>(0, 9)(random) == 0 ? low : static_cast<float>(low + Uniform<double>(0.0, 0.3)(random));
    const float z = static_cast<float>(Uniform<double>(0.2, 4.8)(random));
    // Bounds at the distance to the range's ends, where rounding decides.
    const float gap = z < low ? low - z : (z > high ? z - high : 0.0f);
    const float bound = UniformInt<int>(0, 1)(random) == 1 ? std::nextafter(gap, UniformInt<int>(0, 1)(random) == 1 ? 1.0f : 0.0f)
                                                            : static_cast<float>(Uniform<double>(0.0, 0.2)(random));
    const DepthRange range{low, high};
    if (range.may_hold(z, bound)) continue;
    ++ruled_out;
    // Every float in the range near its ends, and samples across it.
    std::vector<float> depths = {low, high};
    float d = low;
    for (int s = 0; s < 64 && d < high; ++s) depths.push_back(d = std::nextafter(d, high));
    d = high;
    for (int s = 0; s < 64 && d > low; ++s) depths.push_back(d = std::nextafter(d, low));
    for (int s = 0; s < 64; ++s) depths.push_back(static_cast<float>(low + (high - low) * (s / 63.0)));
    for (const float depth : depths) {
      if (depth < low || depth > high) continue;
      REQUIRE_FALSE(std::abs(z - depth) <= bound);
    }
  }
  CHECK(ruled_out > 5000);  // not vacuous
  CHECK_FALSE((DepthRange{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}
                   .may_hold(1.0f, 1.0f)));
  CHECK(DepthRange{1.0f, 2.0f}.may_hold(1.5f, 0.0f));
  CHECK(DepthRange{1.0f, 2.0f}.may_hold(3.0f, std::numeric_limits<float>::quiet_NaN()));
}

TEST_CASE("labels with the background's blocks equal the direct labels on random scenes") {
  std::mt19937_64 random(73);
  size_t dynamic = 0, statics = 0, ruled_out = 0;
  for (int trial = 0; trial < 40; ++trial) {
    LabelSettings settings;
    settings.static_search_px = std::vector<int>{0, 1, 2, 2, 3, 5, 9, 17}[static_cast<size_t>(trial % 8)];
    settings.person_grow_px = trial % 3;
    const Table table(settings);
    const int w = UniformInt<int>(8, 120)(random), h = UniformInt<int>(8, 90)(random);
    const Scene scene(w, h, random);
    const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
    std::vector<DepthRange> storage(DepthBlocks::entries(w, h));
    DepthBlocks blocks;
    blocks.build(scene.background_view(), table.table, Span<DepthRange>(storage.data(), storage.size()));
    for (const bool with_person : {false, true}) {
      const MaskView mask = with_person ? MaskView{scene.person.data(), w, h, static_cast<size_t>(w)} : MaskView{};
      std::vector<uint8_t> scratch(pixels);
      std::vector<PixelLabel> direct(pixels), fast(pixels), unblocked(pixels);
      label_pixels(scene.frame_view(), scene.background_view(), mask, settings, Span<uint8_t>(scratch.data(), pixels),
                   Span<PixelLabel>(direct.data(), pixels));
      label_pixels(scene.frame_view(), scene.background_view(), mask, table.table, settings,
                   Span<uint8_t>(scratch.data(), pixels), Span<PixelLabel>(fast.data(), pixels), &blocks);
      label_pixels(scene.frame_view(), scene.background_view(), mask, table.table, settings,
                   Span<uint8_t>(scratch.data(), pixels), Span<PixelLabel>(unblocked.data(), pixels));
      REQUIRE(fast == direct);
      REQUIRE(unblocked == direct);
      for (int v = 0; v < h; ++v) {
        for (int u = 0; u < w; ++u) {
          const PixelLabel l = fast[static_cast<size_t>(v * w + u)];
          statics += l == PixelLabel::kStatic ? 1u : 0u;
          if (l != PixelLabel::kDynamic) continue;
          ++dynamic;
          const int r = settings.static_search_px;
          const float z = table.table.metres(scene.frame[static_cast<size_t>(v * w + u)]);
          const DepthRange range = blocks.range_of(std::max(0, u - r), std::max(0, v - r), std::min(w - 1, u + r),
                                                   std::min(h - 1, v + r));
          // The window search's own bound (label_pixels' table form).
          const float bound = float_at_most(
              static_threshold_m(z, settings.static_min_threshold_m, settings.static_sigma_factor));
          ruled_out += range.may_hold(z, bound) ? 0u : 1u;
        }
      }
    }
  }
  // Not vacuous: both labels met, and most dynamic pixels' windows ruled out by the blocks.
  CHECK(statics > 10000);
  CHECK(dynamic > 10000);
  CHECK(ruled_out > dynamic / 2);
}

TEST_CASE("blocks of another image size are not used; the labels are the same") {
  std::mt19937_64 random(74);
  const LabelSettings settings;
  const Table table(settings);
  const Scene scene(40, 30, random), other(41, 30, random);
  std::vector<DepthRange> storage(DepthBlocks::entries(41, 30));
  DepthBlocks blocks;
  blocks.build(other.background_view(), table.table, Span<DepthRange>(storage.data(), storage.size()));
  const size_t pixels = 40 * 30;
  std::vector<uint8_t> scratch(pixels);
  std::vector<PixelLabel> direct(pixels), fast(pixels);
  label_pixels(scene.frame_view(), scene.background_view(), MaskView{}, settings, Span<uint8_t>(scratch.data(), pixels),
               Span<PixelLabel>(direct.data(), pixels));
  label_pixels(scene.frame_view(), scene.background_view(), MaskView{}, table.table, settings,
               Span<uint8_t>(scratch.data(), pixels), Span<PixelLabel>(fast.data(), pixels), &blocks);
  CHECK(fast == direct);
  // Storage too small for the image: no blocks.
  DepthBlocks small;
  small.build(scene.background_view(), table.table, Span<DepthRange>(storage.data(), 3));
  CHECK_FALSE(small.covers(40, 30));
}

TEST_CASE("depth table: the valid counts are one interval; counts within the margin pass the centre test") {
  struct Case {
    double unit_m, threshold_m, min_m, max_m;
  };
  for (const Case c : {Case{0.001, 0.02, 0.3, 4.5}, Case{0.0001, 0.02, 0.3, 4.5}, Case{0.00025, 0.0051, 0.5, 12.0},
                       Case{0.0009765625, 20 * 0.0009765625 - 1e-12, 0.3, 4.5}, Case{0.001, 0.0005, 0.3, 4.5}}) {
    LabelSettings settings;
    settings.static_min_threshold_m = c.threshold_m;
    settings.min_depth_m = c.min_m;
    settings.max_depth_m = c.max_m;
    std::vector<float> storage(DepthTable::kEntries);
    DepthTable table;
    table.build(c.unit_m, settings, Span<float>(storage.data(), storage.size()));
    REQUIRE(table.has_valid_interval());
    CHECK(table.centre_threshold_m() == c.threshold_m);
    size_t wrong_validity = 0;
    for (size_t count = 0; count < DepthTable::kEntries; ++count) {
      const bool inside = count >= table.valid_low() && count <= table.valid_high();
      wrong_validity += (table.metres(static_cast<uint16_t>(count)) > 0.0f) != inside ? 1u : 0u;
    }
    CHECK(wrong_validity == 0);
    const int margin = table.centre_count_margin();
    INFO("unit " << c.unit_m << " threshold " << c.threshold_m << " margin " << margin);
    // A sub-count threshold has no margin but 0 (equal counts); the others about threshold / unit.
    CHECK(margin >= static_cast<int>(std::floor(c.threshold_m / c.unit_m)) - 2);
    const float bound = float_at_most(c.threshold_m);
    size_t failing = 0, pairs = 0;
    for (int a = table.valid_low(); a <= table.valid_high(); ++a) {
      for (int d = 0; d <= margin && a + d <= table.valid_high(); ++d) {
        const float za = table.metres(static_cast<uint16_t>(a)), zb = table.metres(static_cast<uint16_t>(a + d));
        failing += std::abs(za - zb) <= bound && std::abs(zb - za) <= bound ? 0u : 1u;
        ++pairs;
      }
    }
    CHECK(failing == 0);
    CHECK(pairs > 4000);  // at least every valid count with itself
  }
}

TEST_CASE("labels: a table built for another centre threshold takes no shortcut; the labels are the direct ones") {
  // Each column a count difference 0..63 to a flat background at 1 m (no
  // search window, no noise growth: dynamic beyond 20 counts). A shortcut
  // taken with the table's 50-count margin would call 21..50 static.
  LabelSettings settings;
  settings.static_search_px = 0;
  settings.static_sigma_factor = 0.0;
  LabelSettings table_settings = settings;
  table_settings.static_min_threshold_m = 0.05;
  const Table table(table_settings);
  REQUIRE(table.table.centre_count_margin() >= 49);
  const int w = 64, h = 9;
  const size_t pixels = static_cast<size_t>(w * h);
  std::vector<uint16_t> background(pixels, 1000), frame(pixels);
  for (size_t k = 0; k < pixels; ++k) frame[k] = static_cast<uint16_t>(1000 + k % static_cast<size_t>(w));
  const DepthView frame_view{frame.data(), w, h, static_cast<size_t>(w), kUnitM};
  const DepthView background_view{background.data(), w, h, static_cast<size_t>(w), kUnitM};
  std::vector<uint8_t> scratch(pixels);
  std::vector<PixelLabel> direct(pixels), fast(pixels);
  label_pixels(frame_view, background_view, MaskView{}, settings, Span<uint8_t>(scratch.data(), pixels),
               Span<PixelLabel>(direct.data(), pixels));
  label_pixels(frame_view, background_view, MaskView{}, table.table, settings, Span<uint8_t>(scratch.data(), pixels),
               Span<PixelLabel>(fast.data(), pixels));
  CHECK(fast == direct);
  size_t dynamic_within_margin = 0;
  for (int u = 21; u <= 50; ++u) dynamic_within_margin += direct[static_cast<size_t>(u)] == PixelLabel::kDynamic;
  CHECK(dynamic_within_margin == 30);  // the case the shortcut would get wrong is there
  // The table built for the labels' own threshold takes it, with the same labels.
  const Table own(settings);
  std::vector<PixelLabel> shortcut(pixels);
  label_pixels(frame_view, background_view, MaskView{}, own.table, settings, Span<uint8_t>(scratch.data(), pixels),
               Span<PixelLabel>(shortcut.data(), pixels));
  CHECK(shortcut == direct);
}
