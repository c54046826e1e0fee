#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "segment/vacated_growth.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A door set in a wall 2.2 m in front of the camera, hinged on its left edge,
// swinging away into the room behind (back wall at 3 m): its face turns away
// from the camera as it opens, which the candidate test cannot judge.
struct SwingingDoor {
  artseg::test::MiniScene scene;
  std::vector<double> states = {0.0, 0.3, 0.6, 0.9, 1.2};
  std::vector<std::vector<uint16_t>> depth_mm;
  artseg::test::OwnedCloud reference;  // the state-0 image's points
  std::vector<bool> on_door;           // per reference point, the truth
  artseg::align::JointEstimate estimate;

  SwingingDoor() {
    scene.camera = artseg::test::mini_camera();  // 1 px = 1.3 cm at the door
    const double z = 2.25, half_z = 0.05;
    scene.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});                  // back wall
    scene.boxes.push_back({Vec3(-0.8, 0, z), Vec3(0.6, 1.5, half_z), false});          // wall, left
    scene.boxes.push_back({Vec3(0.8, 0, z), Vec3(0.6, 1.5, half_z), false});           // wall, right
    scene.boxes.push_back({Vec3(0, -0.75, z), Vec3(0.2, 0.45, half_z), false});        // wall, above
    scene.boxes.push_back({Vec3(0, 0.75, z), Vec3(0.2, 0.45, half_z), false});         // wall, below
    scene.boxes.push_back({Vec3(0, 0, 2.21), Vec3(0.195, 0.295, 0.01), true});         // the door
    // Hinge on the left edge, at the door's front; -y opens it away from the camera.
    scene.joint = artseg::geometry::Joint::revolute(Vec3(0, -1, 0), Vec3(-0.2, 0, 2.2));
    std::vector<uint8_t> part;
    for (double state : states) {
      depth_mm.emplace_back();
      scene.render(state, depth_mm.back(), part);
      if (state == 0.0) {
        for (int v = 0; v < scene.camera.height; ++v) {
          for (int u = 0; u < scene.camera.width; ++u) {
            const size_t k = static_cast<size_t>(v * scene.camera.width + u);
            if (depth_mm.back()[k] == 0) continue;
            const Vec3 p = scene.camera.back_project(u, v, depth_mm.back()[k] * 1e-3);
            reference.add(p.cast<float>(), Vec3f(0, 0, -1), false);
            on_door.push_back(part[k] != 0);
          }
        }
        reference.finish(0.01f);
      }
    }
    estimate.joint = scene.joint;
    estimate.frame_count = static_cast<int>(states.size());
    for (size_t k = 0; k < states.size(); ++k) estimate.states_m_or_rad[k] = states[k];
  }

  // The door's points within 8 cm of its free edge: what the candidate test
  // would have found near the handle.
  std::vector<uint8_t> seed_flags() const {
    std::vector<uint8_t> flags(on_door.size(), 0);
    for (size_t k = 0; k < on_door.size(); ++k) {
      flags[k] = on_door[k] && reference.positions[k].x() > 0.12f ? 1 : 0;
    }
    return flags;
  }

  size_t grow(std::vector<uint8_t>& flags, const std::vector<std::vector<uint16_t>>& frames_mm,
              const std::vector<uint8_t>& person_bits) const {
    std::vector<FrameImage> images(states.size());
    for (size_t f = 1; f < states.size(); ++f) {
      images[f].depth = artseg::cloud::DepthView{frames_mm[f].data(), scene.camera.width, scene.camera.height,
                                                 static_cast<size_t>(scene.camera.width), 0.001};
      images[f].person_bits = Span<const uint8_t>(person_bits.data(), person_bits.size());
    }
    std::vector<int32_t> decided(flags.size());
    std::vector<uint32_t> queue(flags.size());
    return grow_over_vacated(reference.cloud, estimate,
                             Visibility{&scene.camera, Span<const FrameImage>(images.data(), images.size())},
                             artseg::cloud::LabelSettings{}, ClusterSettings{}, GrowSettings{}, 0.035,
                             ClusterScratch{Span<int32_t>(decided.data(), decided.size()),
                                            Span<uint32_t>(queue.data(), queue.size())},
                             Span<uint8_t>(flags.data(), flags.size()));
  }
};

}  // namespace

TEST_CASE("growth over the vacated surface: the whole door, none of the wall") {
  const SwingingDoor door;
  std::vector<uint8_t> flags = door.seed_flags();
  size_t seeds = 0, door_total = 0;
  for (size_t k = 0; k < flags.size(); ++k) {
    seeds += flags[k];
    door_total += door.on_door[k] ? 1u : 0u;
  }
  REQUIRE(seeds > 50);
  REQUIRE(door_total > 4 * seeds);
  const size_t added = door.grow(flags, door.depth_mm, {});
  size_t door_taken = 0, wall_taken = 0, door_interior_missed = 0;
  for (size_t k = 0; k < flags.size(); ++k) {
    if (door.on_door[k]) {
      door_taken += flags[k];
      // Within 9 cm of the hinge the door moves less than min_shift in all but
      // one frame; within search_px (2.6 cm) of the wall the wall is still seen.
      const Vec3f& p = door.reference.positions[k];
      if (flags[k] == 0 && p.x() > -0.11f && p.x() < 0.16f && std::abs(p.y()) < 0.26f) ++door_interior_missed;
    } else {
      wall_taken += flags[k];
    }
  }
  CHECK(added == door_taken - seeds);
  CHECK(wall_taken == 0);
  CHECK(door_interior_missed == 0);            // every point that moved far enough
  CHECK(door_taken >= (door_total * 6) / 10);  // the strips at the hinge and the wall are the rest
}

TEST_CASE("growth over the vacated surface: no say where nothing farther was seen") {
  const SwingingDoor door;
  const size_t pixels = door.depth_mm[0].size();
  const std::vector<uint8_t> seeds = door.seed_flags();
  // The person covers every frame: nothing is judged.
  {
    std::vector<uint8_t> flags = seeds;
    CHECK(door.grow(flags, door.depth_mm, std::vector<uint8_t>((pixels + 7) / 8, 0xff)) == 0);
    CHECK(flags == seeds);
  }
  // Something in front of everything (1 m): nearer says nothing.
  {
    std::vector<std::vector<uint16_t>> near(door.states.size(), std::vector<uint16_t>(pixels, 1000));
    std::vector<uint8_t> flags = seeds;
    CHECK(door.grow(flags, near, {}) == 0);
  }
  // The door never moved (each frame shows the state-0 image): everything stayed.
  {
    std::vector<std::vector<uint16_t>> still(door.states.size(), door.depth_mm[0]);
    std::vector<uint8_t> flags = seeds;
    CHECK(door.grow(flags, still, {}) == 0);
  }
  // No seed, no growth: the part is only grown from what was segmented.
  {
    std::vector<uint8_t> flags(seeds.size(), 0);
    CHECK(door.grow(flags, door.depth_mm, {}) == 0);
  }
}
