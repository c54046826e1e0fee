#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "segment/hidden_growth.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::Vec3;
using namespace artseg::segment;

namespace {

// A drawer set in a cabinet face 2 m in front of the camera, 0.75 m to the
// right of the optical axis, so that pulled 30 cm toward the camera it shows
// its left side, which the reference (the closed drawer) never saw.
struct PulledDrawer {
  artseg::test::MiniScene scene;
  double state = 0.3;
  std::vector<uint16_t> reference_mm, frame_mm;
  std::vector<uint8_t> part;  // the frame's ground truth
  std::vector<artseg::cloud::PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;

  PulledDrawer() {
    scene.camera = artseg::test::mini_camera();
    const double x = 0.75;
    scene.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});                 // back wall
    scene.boxes.push_back({Vec3(x - 0.62, 0, 2.15), Vec3(0.4, 0.6, 0.15), false});     // cabinet, left
    scene.boxes.push_back({Vec3(x + 0.62, 0, 2.15), Vec3(0.4, 0.6, 0.15), false});     // ... right
    scene.boxes.push_back({Vec3(x, -0.4, 2.15), Vec3(0.22, 0.25, 0.15), false});       // ... above
    scene.boxes.push_back({Vec3(x, 0.4, 2.15), Vec3(0.22, 0.25, 0.15), false});        // ... below
    scene.boxes.push_back({Vec3(x, 0, 2.15), Vec3(0.22, 0.15, 0.15), true});           // the drawer
    scene.joint = artseg::geometry::Joint::prismatic(Vec3(0, 0, -1));
    std::vector<uint8_t> unused;
    scene.render(0.0, reference_mm, unused);
    scene.render(state, frame_mm, part);
    const auto pixels = static_cast<size_t>(scene.camera.width * scene.camera.height);
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(reference_mm), artseg::cloud::MaskView{},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<artseg::cloud::PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(scene.camera));
    rays.build(scene.camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
  }

  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), scene.camera.width, scene.camera.height,
                                    static_cast<size_t>(scene.camera.width), 0.001};
  }
  // The drawer's front face at this state: what part_mask() finds.
  bool on_front(size_t k) const { return part[k] != 0 && std::abs(frame_mm[k] - 1700) <= 1; }

  size_t grow(std::vector<uint8_t>& mask, const HiddenGrowSettings& settings = HiddenGrowSettings{}) const {
    return grow_mask_over_hidden(view(frame_mm), Span<const artseg::cloud::PixelLabel>(labels.data(), labels.size()),
                                 rays, artseg::cloud::LabelSettings{}, scene.camera, view(reference_mm),
                                 artseg::geometry::joint_motion(scene.joint, -state), settings,
                                 Span<uint8_t>(mask.data(), mask.size()));
  }
};

}  // namespace

TEST_CASE("hidden growth: a pulled drawer's side joins its front, nothing else does") {
  const PulledDrawer d;
  std::vector<uint8_t> mask(d.part.size(), 0);
  size_t front = 0, side = 0;
  for (size_t k = 0; k < mask.size(); ++k) {
    if (d.on_front(k)) {
      mask[k] = 255;
      ++front;
    } else if (d.part[k] != 0) {
      ++side;
    }
  }
  REQUIRE(front > 500);
  REQUIRE(side > 150);  // the left side, seen at about 15 degrees off its plane
  const size_t added = d.grow(mask);
  size_t side_taken = 0, wrong = 0;
  for (size_t k = 0; k < mask.size(); ++k) {
    CHECK((mask[k] == 0 || mask[k] == 255));  // no working values left behind
    if (mask[k] == 0 || d.on_front(k)) continue;
    if (d.part[k] != 0) {
      ++side_taken;
    } else {
      ++wrong;
    }
  }
  CHECK(added == side_taken + wrong);
  CHECK(side_taken >= side * 9 / 10);
  CHECK(wrong == 0);  // not the cabinet, not the wall seen past the drawer's edges
}

TEST_CASE("hidden growth: off, or with nothing to grow from, the mask is unchanged") {
  const PulledDrawer d;
  std::vector<uint8_t> mask(d.part.size(), 0);
  CHECK(d.grow(mask) == 0);
  for (uint8_t m : mask) CHECK(m == 0);
  for (size_t k = 0; k < mask.size(); ++k) mask[k] = d.on_front(k) ? 255 : 0;
  const std::vector<uint8_t> before = mask;
  HiddenGrowSettings off;
  off.enabled = false;
  CHECK(d.grow(mask, off) == 0);
  CHECK(mask == before);
}

namespace {

// Flat depth images on the test camera: the reference a wall at 2 m; the
// frame a part seed (columns < 60, at 2 m, given in the mask) next to a
// region at `region_mm` (columns 60 .. 99), wall elsewhere.
struct FlatScene {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  std::vector<uint16_t> reference_mm, frame_mm;
  std::vector<uint8_t> mask;
  std::vector<artseg::cloud::PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;

  explicit FlatScene(uint16_t region_mm) {
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    reference_mm.assign(pixels, 2000);
    frame_mm.assign(pixels, 2000);
    mask.assign(pixels, 0);
    for (size_t k = 0; k < pixels; ++k) {
      const auto u = static_cast<int>(k % static_cast<size_t>(camera.width));
      if (u < 60) mask[k] = 255;
      if (u >= 60 && u < 100) frame_mm[k] = region_mm;
    }
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(reference_mm), artseg::cloud::MaskView{},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<artseg::cloud::PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
  }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), camera.width, camera.height, static_cast<size_t>(camera.width), 0.001};
  }
  // The region's pixels taken after growing with the frame moved back by
  // back_z_m along the optical axis.
  size_t grow(double back_z_m) {
    artseg::geometry::RigidMotion T_ref_frame;
    T_ref_frame.translation = Vec3(0, 0, back_z_m);
    grow_mask_over_hidden(view(frame_mm), Span<const artseg::cloud::PixelLabel>(labels.data(), labels.size()), rays,
                          artseg::cloud::LabelSettings{}, camera, view(reference_mm), T_ref_frame,
                          HiddenGrowSettings{}, Span<uint8_t>(mask.data(), mask.size()));
    size_t taken = 0;
    for (size_t k = 0; k < mask.size(); ++k) {
      const auto u = static_cast<int>(k % static_cast<size_t>(camera.width));
      if (u >= 60 && u < 100 && mask[k] == 255) ++taken;
      if (u >= 100) CHECK(mask[k] == 0);  // the static wall is never taken
    }
    return taken;
  }
};

}  // namespace

TEST_CASE("hidden growth: not through where the part was, only what stands out of the furniture") {
  const size_t region = 40 * 144;
  SECTION("a face 4 cm in front of the reference, behind it once moved back: taken") {
    FlatScene scene(1960);
    CHECK(scene.grow(0.06) == region);
  }
  SECTION("a surface 5 cm beyond the reference at its own pixel (a chest's inside seen past the lid): not taken") {
    // Moved back it lies behind the reference surface, which the rule
    // before this one took.
    FlatScene scene(2050);
    CHECK(scene.grow(0.0) == 0);
    FlatScene moved(2050);
    CHECK(moved.grow(0.06) == 0);
  }
}
