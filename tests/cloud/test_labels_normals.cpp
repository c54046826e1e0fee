#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "cloud/depth_noise.hpp"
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
  // Both forms (OR of shifted rows up to 16 px, running counts above) and a
  // radius beyond the image.
  for (int radius : {0, 1, 4, 7, 16, 17, 40, 500}) {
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
