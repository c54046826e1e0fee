#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "cloud/depth_blocks.hpp"
#include "cloud/depth_noise.hpp"
#include "cloud/depth_table.hpp"
#include "cloud/labels.hpp"
#include "cloud/normals.hpp"
#include "cloud/ray_table.hpp"
#include "support/test_camera.hpp"

using artseg::Span;
using namespace artseg::cloud;

namespace {

constexpr int kW = 80;
constexpr int kH = 60;

artseg::geometry::PinholeCamera camera() { return artseg::test::centred_camera(kW, kH, 70.0); }

struct Rays {
  std::vector<Vec2f> storage = std::vector<Vec2f>(kW * kH);
  RayTable table;
  Rays() { table.build(camera(), Span<Vec2f>(storage.data(), storage.size())); }
};

size_t at(int u, int v) { return static_cast<size_t>(v * kW + u); }

}  // namespace

TEST_CASE("the static threshold is the authors' 20 mm, growing with the noise model") {
  CHECK(static_threshold_m(1.0, 0.02, 3.0) == 0.02);
  CHECK(axial_noise_m(2.0) == Approx(1e-3 * (1.5 - 1.0 + 1.2)));
  CHECK(static_threshold_m(4.0, 0.005, 3.0) == Approx(3.0 * axial_noise_m(4.0)));
  CHECK(axial_noise_m(2.0, 1.2) > axial_noise_m(2.0, 0.0));
}

TEST_CASE("dilate_mask equals the brute-force box dilation") {
  std::mt19937_64 rng(4);
  // Rows padded beyond the width (the padding set: it must not leak in).
  constexpr size_t kStride = kW + 3;
  std::vector<uint8_t> mask(kStride * kH, 0);
  for (size_t v = 0; v < kH; ++v)
    for (size_t u = kW; u < kStride; ++u) mask[v * kStride + u] = 1;
  for (int k = 0; k < 25; ++k) mask[static_cast<size_t>(rng() % kH) * kStride + static_cast<size_t>(rng() % kW)] = 255;
  // Both forms (window ORs up to 16 px, their doubling ending on a power of two
  // or not; running counts above) and a radius beyond the image.
  for (int radius : {0, 1, 2, 3, 4, 5, 7, 8, 15, 16, 17, 40, 500}) {
    std::vector<uint8_t> temp(kW * kH), out(kW * kH);
    dilate_mask(MaskView{mask.data(), kW, kH, kStride}, radius, Span<uint8_t>(temp.data(), temp.size()),
                Span<uint8_t>(out.data(), out.size()));
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        bool expected = false;
        for (int y = std::max(0, v - radius); y <= std::min(kH - 1, v + radius); ++y) {
          for (int x = std::max(0, u - radius); x <= std::min(kW - 1, u + radius); ++x) {
            if (mask[static_cast<size_t>(y) * kStride + static_cast<size_t>(x)]) expected = true;
          }
        }
        REQUIRE(out[at(u, v)] == (expected ? 1 : 0));
      }
    }
  }
}

// Images no wider or taller than the radius: the window ORs' prefix columns
// and rows cover the whole image, and their doubling passes find no row or
// column far enough to OR.
TEST_CASE("dilate_mask on images smaller than its window") {
  std::mt19937_64 rng(5);
  for (int w = 1; w <= 6; ++w) {
    for (int h = 1; h <= 5; ++h) {
      std::vector<uint8_t> mask(static_cast<size_t>(w * h), 0);
      for (uint8_t& m : mask) m = static_cast<uint8_t>(rng() % 4 == 0 ? 255 : 0);
      for (int radius = 0; radius <= 8; ++radius) {
        std::vector<uint8_t> temp(mask.size()), out(mask.size());
        dilate_mask(MaskView{mask.data(), w, h, static_cast<size_t>(w)}, radius,
                    Span<uint8_t>(temp.data(), temp.size()), Span<uint8_t>(out.data(), out.size()));
        for (int v = 0; v < h; ++v) {
          for (int u = 0; u < w; ++u) {
            bool expected = false;
            for (int y = std::max(0, v - radius); y <= std::min(h - 1, v + radius); ++y) {
              for (int x = std::max(0, u - radius); x <= std::min(w - 1, u + radius); ++x) {
                if (mask[static_cast<size_t>(y * w + x)] != 0) expected = true;
              }
            }
            CAPTURE(w, h, radius, u, v);
            REQUIRE(out[static_cast<size_t>(v * w + u)] == (expected ? 1 : 0));
          }
        }
      }
    }
  }
}

TEST_CASE("pixel labels: invalid, person (grown), static, dynamic") {
  std::vector<uint16_t> bg(kW * kH, 2000), frame(kW * kH, 2010);  // 1 cm: static
  frame[at(10, 10)] = 0;        // no measurement
  frame[at(11, 10)] = 6000;     // beyond range
  frame[at(20, 20)] = 1900;     // 10 cm closer: dynamic
  for (int v = 27; v <= 33; ++v)
    for (int u = 27; u <= 33; ++u) bg[at(u, v)] = 0;  // background unknown around (30, 30): dynamic
  std::vector<uint8_t> person(kW * kH, 0);
  person[at(50, 40)] = 255;
  std::vector<uint8_t> scratch(kW * kH);
  std::vector<PixelLabel> labels(kW * kH);
  LabelSettings settings;
  label_pixels(DepthView{frame.data(), kW, kH, kW, 0.001}, DepthView{bg.data(), kW, kH, kW, 0.001},
               MaskView{person.data(), kW, kH, kW}, settings,
               Span<uint8_t>(scratch.data(), scratch.size()),
               Span<PixelLabel>(labels.data(), labels.size()));
  CHECK(labels[at(10, 10)] == PixelLabel::kInvalid);
  CHECK(labels[at(11, 10)] == PixelLabel::kInvalid);
  CHECK(labels[at(20, 20)] == PixelLabel::kDynamic);
  CHECK(labels[at(30, 30)] == PixelLabel::kDynamic);
  CHECK(labels[at(50, 40)] == PixelLabel::kPerson);
  CHECK(labels[at(54, 44)] == PixelLabel::kPerson);  // grown by 4 px
  CHECK(labels[at(55, 40)] == PixelLabel::kStatic);
  CHECK(labels[at(0, 0)] == PixelLabel::kStatic);
  // Without a mask nobody is a person.
  label_pixels(DepthView{frame.data(), kW, kH, kW, 0.001}, DepthView{bg.data(), kW, kH, kW, 0.001},
               MaskView{}, settings, Span<uint8_t>(scratch.data(), scratch.size()),
               Span<PixelLabel>(labels.data(), labels.size()));
  CHECK(labels[at(50, 40)] == PixelLabel::kStatic);
}

TEST_CASE("a depth edge that jitters by a pixel is static, real motion is not") {
  std::vector<uint16_t> bg(kW * kH), frame(kW * kH);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      bg[at(u, v)] = u < 40 ? 1500 : 2500;      // an edge at column 40
      frame[at(u, v)] = u < 41 ? 1500 : 2500;   // seen one pixel to the right
    }
  }
  frame[at(10, 10)] = 1400;  // 10 cm of real motion
  std::vector<uint8_t> scratch(kW * kH);
  std::vector<PixelLabel> labels(kW * kH);
  LabelSettings settings;
  const auto label = [&](int search_px) {
    settings.static_search_px = search_px;
    label_pixels(DepthView{frame.data(), kW, kH, kW, 0.001}, DepthView{bg.data(), kW, kH, kW, 0.001}, MaskView{},
                 settings, Span<uint8_t>(scratch.data(), scratch.size()),
                 Span<PixelLabel>(labels.data(), labels.size()));
  };
  label(0);
  CHECK(labels[at(40, 20)] == PixelLabel::kDynamic);  // without the search the edge "moves"
  label(2);
  CHECK(labels[at(40, 20)] == PixelLabel::kStatic);
  CHECK(labels[at(10, 10)] == PixelLabel::kDynamic);
}

TEST_CASE("normals of a tilted plane match the analytic normal and face the camera") {
  const Rays rays;
  // Plane n . p = d with n = normalize(0.3, -0.2, -1), through (0, 0, 2).
  const Vec3f n = Vec3f(0.3f, -0.2f, -1.0f).normalized();
  const float d = n.dot(Vec3f(0, 0, 2));
  std::vector<uint16_t> depth(kW * kH);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Vec2f r = rays.table.ray(at(u, v));
      const float z = d / n.dot(Vec3f(r.x(), r.y(), 1.0f));
      depth[at(u, v)] = static_cast<uint16_t>(std::lround(z * 10000.0f));  // 0.1 mm units
    }
  }
  const DepthView view{depth.data(), kW, kH, kW, 0.0001};
  LabelSettings range;
  for (auto [u, v] : {std::pair{40, 30}, {2, 2}, {77, 57}, {10, 50}}) {
    Vec3f normal;
    const float z = depth_or_zero_m(view.at(u, v), view.unit_m, range);
    REQUIRE(normal_at(view, rays.table, range, u, v, z, NormalSettings{}, normal));
    CHECK(normal.dot(n) == Approx(1.0).margin(2e-3));
  }
  // An isolated valid pixel has no normal.
  std::vector<uint16_t> lonely(kW * kH, 0);
  lonely[at(40, 30)] = 2000;
  Vec3f normal;
  CHECK_FALSE(normal_at(DepthView{lonely.data(), kW, kH, kW, 0.001}, rays.table, range, 40, 30,
                        2.0f, NormalSettings{}, normal));
}

TEST_CASE("table labels equal the direct labels at every depth difference around the thresholds") {
  // Each third row holds one depth, each third column another difference to
  // the background (in counts, through both thresholds and beyond), so the
  // float comparison of the table form meets the double threshold's edge
  // exactly; the pixels between have no background (so the search window
  // finds no other match).
  constexpr int kCols = 240;
  constexpr int kRows = 96;
  const size_t pixels = static_cast<size_t>(kCols * kRows);
  struct Case {
    double unit_m;
    double min_threshold_m;
    double sigma_factor;
    int search_px;
  };
  for (const Case c : {Case{0.001, 0.02, 3.0, 2}, Case{0.0001, 0.02, 3.0, 0}, Case{0.0001, 0.0123, 9.0, 2},
                       Case{0.00025, 0.0051, 30.0, 1},
                       // Depths and differences exact in float (2^-10 m counts), the threshold
                       // just below 20 counts: a float rounded to nearest would let 20 counts match.
                       Case{0.0009765625, 20 * 0.0009765625 - 1e-12, 3.0, 2}}) {
    LabelSettings settings;
    settings.static_min_threshold_m = c.min_threshold_m;
    settings.static_sigma_factor = c.sigma_factor;
    settings.static_search_px = c.search_px;
    std::vector<float> table_storage(DepthTable::kEntries);
    DepthTable table;
    table.build(c.unit_m, settings, Span<float>(table_storage.data(), table_storage.size()));
    std::vector<uint16_t> frame(pixels), background(pixels);
    std::vector<uint8_t> person(pixels, 0);
    const auto threshold_counts = [&](double z_m) {
      return static_threshold_m(z_m, c.min_threshold_m, c.sigma_factor) / c.unit_m;
    };
    for (int v = 0; v < kRows; ++v) {
      const double z_m = std::min(0.35 + 0.043 * v, 4.4);
      const auto count = static_cast<int>(z_m / c.unit_m);
      // Every whole difference from 20 counts inside to 20 outside the threshold, both signs.
      const auto edge = static_cast<int>(threshold_counts(z_m));
      for (int u = 0; u < kCols; ++u) {
        const int j = (u / 3) % 40;
        const int d = (u / 3 < 40 ? -1 : 1) * (edge - 20 + j);
        const size_t k = static_cast<size_t>(v * kCols + u);
        frame[k] = static_cast<uint16_t>(count);
        background[k] = static_cast<uint16_t>(std::clamp(count + d, 0, 65535));
        if (u % 3 != 0 || v % 3 != 0 || (u * 7 + v * 3) % 23 == 0) background[k] = 0;
        if ((u + v) % 31 == 0) person[k] = 1;
      }
    }
    const DepthView frame_view{frame.data(), kCols, kRows, kCols, c.unit_m};
    const DepthView background_view{background.data(), kCols, kRows, kCols, c.unit_m};
    std::vector<uint8_t> scratch(pixels);
    std::vector<PixelLabel> direct(pixels), fast(pixels);
    for (const bool with_person : {false, true}) {
      const MaskView mask = with_person ? MaskView{person.data(), kCols, kRows, kCols} : MaskView{};
      label_pixels(frame_view, background_view, mask, settings, Span<uint8_t>(scratch.data(), pixels),
                   Span<PixelLabel>(direct.data(), pixels));
      label_pixels(frame_view, background_view, mask, table, settings, Span<uint8_t>(scratch.data(), pixels),
                   Span<PixelLabel>(fast.data(), pixels));
      CHECK(direct == fast);
      // With the background's blocks (depth_blocks.hpp): the same labels at the thresholds' edges.
      std::vector<DepthRange> block_storage(DepthBlocks::entries(kCols, kRows));
      DepthBlocks blocks;
      blocks.build(background_view, table, Span<DepthRange>(block_storage.data(), block_storage.size()));
      std::vector<PixelLabel> blocked(pixels);
      label_pixels(frame_view, background_view, mask, table, settings, Span<uint8_t>(scratch.data(), pixels),
                   Span<PixelLabel>(blocked.data(), pixels), &blocks);
      CHECK(direct == blocked);
      size_t statics = 0, dynamic = 0;  // on the grid of compared pixels: both sides of the thresholds are met
      for (int v = 0; v < kRows; v += 3) {
        for (int u = 0; u < kCols; u += 3) {
          const PixelLabel l = fast[static_cast<size_t>(v * kCols + u)];
          statics += l == PixelLabel::kStatic ? 1u : 0u;
          dynamic += l == PixelLabel::kDynamic ? 1u : 0u;
        }
      }
      CHECK(statics > 400);
      CHECK(dynamic > 400);
    }
  }
}

TEST_CASE("add_person_labels on the labels without a mask gives the labels with it") {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> count_noise(-30, 30);
  std::uniform_int_distribution<int> any(0, 99);
  const size_t pixels = static_cast<size_t>(kW * kH);
  std::vector<uint16_t> bg(pixels), frame(pixels);
  std::vector<uint8_t> person(pixels, 0);
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const size_t k = at(u, v);
      bg[k] = static_cast<uint16_t>(1500 + 10 * u);
      frame[k] = static_cast<uint16_t>(static_cast<int>(bg[k]) + count_noise(rng));
      const int r = any(rng);
      if (r < 5) frame[k] = 0;          // no measurement: never a person
      else if (r < 8) frame[k] = 6000;  // out of range: neither
      if ((u - 30) * (u - 30) + (v - 25) * (v - 25) < 60 || (u == 70 && v > 40)) person[k] = 1;
    }
  }
  LabelSettings settings;
  std::vector<float> table_storage(DepthTable::kEntries);
  DepthTable table;
  table.build(0.001, settings, Span<float>(table_storage.data(), table_storage.size()));
  const DepthView frame_view{frame.data(), kW, kH, kW, 0.001};
  const DepthView bg_view{bg.data(), kW, kH, kW, 0.001};
  const MaskView mask{person.data(), kW, kH, kW};
  std::vector<uint8_t> scratch(pixels), grown(pixels), temp(pixels);
  std::vector<PixelLabel> with_mask(pixels), added(pixels);
  label_pixels(frame_view, bg_view, mask, table, settings, Span<uint8_t>(scratch.data(), pixels),
               Span<PixelLabel>(with_mask.data(), pixels));
  label_pixels(frame_view, bg_view, MaskView{}, table, settings, Span<uint8_t>(grown.data(), pixels),
               Span<PixelLabel>(added.data(), pixels));
  add_person_labels(mask, settings, Span<uint8_t>(temp.data(), pixels), Span<uint8_t>(grown.data(), pixels),
                    Span<PixelLabel>(added.data(), pixels));
  CHECK(added == with_mask);
  CHECK(grown == scratch);  // the grown mask, as label_pixels leaves it
  size_t persons = 0, invalid_under_mask = 0;
  for (size_t k = 0; k < pixels; ++k) {
    persons += with_mask[k] == PixelLabel::kPerson ? 1u : 0u;
    invalid_under_mask += scratch[k] != 0 && with_mask[k] == PixelLabel::kInvalid ? 1u : 0u;
  }
  CHECK(persons > 200);            // the mask, grown, is there
  CHECK(invalid_under_mask > 5);   // ... and has invalid pixels that stay invalid
}
