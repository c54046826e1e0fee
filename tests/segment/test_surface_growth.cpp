#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "segment/part_mask.hpp"
#include "segment/surface_growth.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::cloud::PixelLabel;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A sliding door (x < 0, z = 2 m) 2.5 cm in front of the cabinet face
// (x >= 0), sampled every cm in the reference. The segmentation left the
// door's upper right strip out (x in [-0.12, 0), y < 0: wider than
// part_mask's vote). The frame sees the door slid 15 cm to the left (more
// than the strip's width, as the catalog's sliding door is by mid-motion): the
// pixels it vacated show the cabinet face behind it. The oracle: a pixel is
// the door when its point's x (in the frame) is left of the slid door's edge
// by more than a pixel.
struct StripDoor {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> background_mm;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;

  StripDoor() {
    for (int i = -40; i <= 40; ++i) {
      for (int j = -20; j <= 20; ++j) {
        const bool door = i < 0;
        reference.add(Vec3f(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), door ? 2.0f : 2.025f),
                      Vec3f(0, 0, -1), false);
        const bool strip = i >= -12 && j < 0;
        flags.push_back(door && !strip ? 1 : 0);
      }
    }
    reference.finish(0.01f);
    background_mm = render(0.0);
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
  }
  double x_m(int u) const { return (u - camera.cx) / camera.fx * 2.0; }
  double y_m(int v) const { return (v - camera.cy) / camera.fy * 2.0; }
  // The door slid by slide_m along x and pulled by pull_m toward the camera.
  std::vector<uint16_t> render(double slide_m, double pull_m = 0.0) const {
    std::vector<uint16_t> mm(static_cast<size_t>(camera.width * camera.height));
    const auto door_mm = static_cast<uint16_t>(std::lround(1000.0 * (2.0 - pull_m)));
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        mm[static_cast<size_t>(v * camera.width + u)] = x_m(u) < slide_m ? door_mm : 2025;
      }
    }
    return mm;
  }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), camera.width, camera.height, static_cast<size_t>(camera.width), 0.001};
  }
  // part_mask(), then grow_mask_over_surface() when grow.
  std::vector<uint8_t> mask(double slide_m, const SurfaceGrowSettings& grow, size_t* added = nullptr,
                            double pull_m = 0.0) const {
    const std::vector<uint16_t> frame_mm = render(slide_m, pull_m);
    std::vector<PixelLabel> labels(frame_mm.size());
    std::vector<uint8_t> scratch(frame_mm.size());
    artseg::cloud::label_pixels(view(frame_mm), view(background_mm), artseg::cloud::MaskView{},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<PixelLabel>(labels.data(), labels.size()));
    const Span<const uint8_t> part(flags.data(), flags.size());
    const Box3f box = part_bounds(reference.cloud, part, 0.03f);
    artseg::geometry::RigidMotion T_ref_frame;
    T_ref_frame.translation = artseg::Vec3(-slide_m, 0.0, pull_m);
    std::vector<uint8_t> out(frame_mm.size());
    const Span<const PixelLabel> label_span(labels.data(), labels.size());
    part_mask(view(frame_mm), label_span, rays, artseg::cloud::LabelSettings{}, reference.cloud, part, box,
              T_ref_frame, 0.03f, PartMaskSettings{}, Span<uint8_t>(out.data(), out.size()));
    const size_t grown =
        grow_mask_over_surface(view(frame_mm), label_span, rays, artseg::cloud::LabelSettings{}, reference.cloud, part,
                               box, T_ref_frame, 0.03f, PartMaskSettings{}, grow, Span<uint8_t>(out.data(), out.size()),
                               view(background_mm));
    if (added != nullptr) *added = grown;
    return out;
  }
  struct Tally {
    size_t door = 0, door_on_mask = 0, strip = 0, strip_on_mask = 0, off_door_on_mask = 0;
  };
  Tally tally(const std::vector<uint8_t>& mask, double slide_m) const {
    Tally t;
    const double pixel_m = 2.0 / camera.fx;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const double x_ref = x_m(u) - slide_m, y = y_m(v);
        if (std::abs(y) > 0.18 || x_ref < -0.37) continue;
        const bool on_mask = mask[static_cast<size_t>(v * camera.width + u)] == 255;
        if (x_ref < -2.0 * pixel_m) {
          ++t.door;
          if (on_mask) ++t.door_on_mask;
          if (x_ref > -0.12 + 0.03 && y < -2.0 * pixel_m) {  // the strip, a vote radius inside it
            ++t.strip;
            if (on_mask) ++t.strip_on_mask;
          }
        } else if (x_ref > 2.0 * pixel_m && on_mask) {
          ++t.off_door_on_mask;
        }
      }
    }
    return t;
  }
};

}  // namespace

TEST_CASE("surface growth: the slid door's strip the segmentation left out is taken; the cabinet is not") {
  const StripDoor scene;
  SurfaceGrowSettings off;
  off.enabled = false;
  const double slide_m = -0.15;
  size_t added = 0;
  const StripDoor::Tally grown = scene.tally(scene.mask(slide_m, SurfaceGrowSettings{}, &added), slide_m);
  const StripDoor::Tally plain = scene.tally(scene.mask(slide_m, off), slide_m);
  REQUIRE(grown.strip > 50);
  // part_mask alone: the strip's points, moved back, are not on the part.
  CHECK(plain.strip_on_mask == 0);
  CHECK(grown.strip_on_mask == grown.strip);
  CHECK(grown.door_on_mask == grown.door);
  CHECK(grown.off_door_on_mask == 0);  // the cabinet face: 2.5 cm behind, explained by the static scene
  CHECK(added >= grown.strip);
  // Slid less than the strip's width, the strip's pixels over its own
  // reference place stay out (left where they are, their points are the
  // strip's, off the part): only the part of it over the segmented door is taken.
  const StripDoor::Tally part_way = scene.tally(scene.mask(-0.06, SurfaceGrowSettings{}), -0.06);
  CHECK(part_way.strip_on_mask > 0);
  CHECK(part_way.strip_on_mask < part_way.strip);
  CHECK(part_way.off_door_on_mask == 0);
}

TEST_CASE("surface growth: at rest the static scene explains the strip (it stays out), and nothing else is taken") {
  const StripDoor scene;
  size_t added = 0;
  const StripDoor::Tally t = scene.tally(scene.mask(0.0, SurfaceGrowSettings{}, &added), 0.0);
  REQUIRE(t.strip > 50);
  // Unmoved, the strip's points are its own reference points, off the part:
  // indistinguishable from a static surface beside the part (a known limit).
  CHECK(t.strip_on_mask == 0);
  CHECK(t.off_door_on_mask == 0);
  CHECK(added == 0);
}

TEST_CASE("surface growth: a door pulled toward the camera (dynamic pixels) gets its strip; the cabinet does not") {
  const StripDoor scene;
  SurfaceGrowSettings off;
  off.enabled = false;
  const double pull_m = 0.05;  // 5 cm in front of where the reference saw it: dynamic
  const StripDoor::Tally grown = scene.tally(scene.mask(0.0, SurfaceGrowSettings{}, nullptr, pull_m), 0.0);
  const StripDoor::Tally plain = scene.tally(scene.mask(0.0, off, nullptr, pull_m), 0.0);
  REQUIRE(grown.strip > 50);
  CHECK(plain.strip_on_mask == 0);
  CHECK(grown.strip_on_mask == grown.strip);
  CHECK(grown.door_on_mask == grown.door);
  CHECK(grown.off_door_on_mask == 0);
}
