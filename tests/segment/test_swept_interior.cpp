#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "segment/part_mask.hpp"
#include "segment/swept_interior.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// An open drawer box (front, floor, sides, back; 50 cm deep) set in a cabinet
// face 2 m in front of the camera, low in the image, so that pulled 30 cm
// toward the camera it shows, over its front's top edge and through the
// opening the front left, its inside (the back's inner face, the floor): farther
// than the closed front the reference saw at those pixels.
struct OpenDrawer {
  artseg::test::MiniScene scene;
  double state = 0.3;
  std::vector<uint16_t> reference_mm, frame_mm;
  std::vector<uint8_t> reference_part, part;  // the ground truth
  std::vector<artseg::cloud::PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage, bound_storage;
  artseg::cloud::RayTable rays;
  artseg::cloud::RayTable bounded_rays;  // with row and column bounds, as the estimator's
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> part_flags;
  Box3f part_box;

  OpenDrawer() {
    scene.camera = artseg::test::mini_camera();
    const auto block = [&](const Vec3& low, const Vec3& high, bool moving) {
      scene.boxes.push_back({0.5 * (low + high), 0.5 * (high - low), moving});
    };
    block(Vec3(-3, -3, 3.0), Vec3(3, 3, 3.02), false);         // back wall
    block(Vec3(-0.8, -0.4, 2.0), Vec3(-0.25, 1.1, 2.6), false);  // cabinet, left of the opening
    block(Vec3(0.25, -0.4, 2.0), Vec3(0.8, 1.1, 2.6), false);    // ... right
    block(Vec3(-0.25, -0.4, 2.0), Vec3(0.25, 0.6, 2.6), false);  // ... above
    block(Vec3(-0.25, 0.85, 2.0), Vec3(0.25, 1.1, 2.6), false);  // ... below
    block(Vec3(-0.25, 0.6, 2.0), Vec3(0.25, 0.85, 2.02), true);    // the drawer's front
    block(Vec3(-0.24, 0.83, 2.02), Vec3(0.24, 0.85, 2.5), true);   // ... floor
    block(Vec3(-0.24, 0.62, 2.02), Vec3(-0.22, 0.85, 2.5), true);  // ... sides
    block(Vec3(0.22, 0.62, 2.02), Vec3(0.24, 0.85, 2.5), true);
    block(Vec3(-0.24, 0.62, 2.48), Vec3(0.24, 0.85, 2.5), true);   // ... back
    scene.joint = artseg::geometry::Joint::prismatic(Vec3(0, 0, -1));
    scene.render(0.0, reference_mm, reference_part);
    scene.render(state, frame_mm, part);
    const auto pixels = static_cast<size_t>(scene.camera.width * scene.camera.height);
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(reference_mm), artseg::cloud::MaskView{},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<artseg::cloud::PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(scene.camera));
    rays.build(scene.camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
    bound_storage.resize(artseg::cloud::RayTable::bound_entries(scene.camera));
    bounded_rays.build(scene.camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()),
                       Span<artseg::cloud::Vec2f>(bound_storage.data(), bound_storage.size()));
    // The reference cloud: every pixel's point (all faces seen face the camera).
    for (int v = 0; v < scene.camera.height; ++v) {
      for (int u = 0; u < scene.camera.width; ++u) {
        const size_t k = static_cast<size_t>(v * scene.camera.width + u);
        if (reference_mm[k] == 0) continue;
        reference.add(scene.camera.back_project(u, v, reference_mm[k] * 1e-3).cast<float>(), Vec3f(0, 0, -1), false);
        part_flags.push_back(reference_part[k] != 0 ? 1 : 0);
      }
    }
    reference.finish(0.015f);
    part_box = part_bounds(reference.cloud, Span<const uint8_t>(part_flags.data(), part_flags.size()), 0.05f);
  }

  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), scene.camera.width, scene.camera.height,
                                    static_cast<size_t>(scene.camera.width), 0.001};
  }
  // The drawer's inside: part pixels seen farther than the closed front.
  bool inside(size_t k) const { return part[k] != 0 && frame_mm[k] > reference_mm[k] + 20; }

  size_t take(std::vector<uint8_t>& mask, const artseg::geometry::Joint& joint,
              const SweptInteriorSettings& settings = SweptInteriorSettings{}) const {
    // Over the whole image, and over the rows and columns of the swept box's
    // window only (the estimator's form): the same pixels.
    std::vector<uint8_t> windowed = mask;
    const size_t added = take_with(rays, mask, joint, settings);
    CHECK(take_with(bounded_rays, windowed, joint, settings) == added);
    CHECK(windowed == mask);
    return added;
  }
  size_t take_with(const artseg::cloud::RayTable& table, std::vector<uint8_t>& mask,
                   const artseg::geometry::Joint& joint, const SweptInteriorSettings& settings) const {
    return take_swept_interior(view(frame_mm), Span<const artseg::cloud::PixelLabel>(labels.data(), labels.size()),
                               table, artseg::cloud::LabelSettings{}, reference.cloud,
                               Span<const uint8_t>(part_flags.data(), part_flags.size()), part_box, joint, settings,
                               Span<uint8_t>(mask.data(), mask.size()));
  }
};

}  // namespace

TEST_CASE("swept interior: a pulled drawer's inside seen through its opening, nothing else") {
  const OpenDrawer d;
  size_t inside = 0;
  for (size_t k = 0; k < d.part.size(); ++k) inside += d.inside(k) ? 1u : 0u;
  REQUIRE(inside > 150);
  std::vector<uint8_t> mask(d.part.size(), 0);
  const size_t added = d.take(mask, d.scene.joint);
  size_t inside_taken = 0, wrong = 0;
  for (size_t k = 0; k < mask.size(); ++k) {
    CHECK((mask[k] == 0 || mask[k] == 255));
    if (mask[k] == 0) continue;
    if (d.inside(k)) {
      ++inside_taken;
    } else if (d.part[k] == 0) {
      ++wrong;
    }
  }
  CAPTURE(inside, inside_taken, wrong, added);
  CHECK(inside_taken >= inside * 9 / 10);
  CHECK(wrong == 0);  // not the cabinet face, not the opening's jambs beside the front's outline, not the wall
  // What the mask holds already stays, and is not counted.
  const std::vector<uint8_t> before = mask;
  CHECK(d.take(mask, d.scene.joint) == 0);
  CHECK(mask == before);
}

TEST_CASE("swept interior: nothing for a revolute joint, a motion along the face, or when off") {
  const OpenDrawer d;
  std::vector<uint8_t> mask(d.part.size(), 0);
  // Hinged at the front's bottom edge: what lies behind a lid's or a door's
  // closed place is the furniture's inside.
  CHECK(d.take(mask, artseg::geometry::Joint::revolute(Vec3(1, 0, 0), Vec3(0, 0.85, 2.0))) == 0);
  // Sliding along the face: the line from a point behind it never meets it.
  CHECK(d.take(mask, artseg::geometry::Joint::prismatic(Vec3(1, 0, 0))) == 0);
  SweptInteriorSettings off;
  off.enabled = false;
  CHECK(d.take(mask, d.scene.joint, off) == 0);
  for (uint8_t m : mask) CHECK(m == 0);
}
