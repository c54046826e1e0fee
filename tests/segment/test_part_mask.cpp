#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "segment/part_mask.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::cloud::PixelLabel;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A door face 2 m in front of the camera (1 px = 1.2 cm), segmented in the
// reference, seen unmoved in the frame. The hand stands 2.5 cm in front of it
// over a 9 x 9 px square; the person mask covers that square grown by 6 px (a
// segmenter's mask is grown; the labels grow it by 4 px more).
struct DoorBehindHand {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> background_mm, frame_mm;
  std::vector<uint8_t> person;
  std::vector<PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;
  const int hand_u = 96, hand_v = 72;

  DoorBehindHand() {
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        reference.add(Vec3f(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), 2.0f), Vec3f(0, 0, -1), false);
        flags.push_back(1);
      }
    }
    reference.finish(0.01f);
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    background_mm.assign(pixels, 2000);
    frame_mm.assign(pixels, 2000);
    person.assign(pixels, 0);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const int du = std::abs(u - hand_u), dv = std::abs(v - hand_v);
        const size_t k = index(u, v);
        if (du <= 4 && dv <= 4) frame_mm[k] = 1975;
        if (du <= 10 && dv <= 10) person[k] = 255;
      }
    }
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(background_mm),
                                artseg::cloud::MaskView{person.data(), camera.width, camera.height,
                                                        static_cast<size_t>(camera.width)},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
  }
  size_t index(int u, int v) const { return static_cast<size_t>(v * camera.width + u); }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), camera.width, camera.height, static_cast<size_t>(camera.width), 0.001};
  }
  std::vector<uint8_t> mask() const {
    std::vector<uint8_t> out(labels.size());
    const Span<const uint8_t> part(flags.data(), flags.size());
    part_mask(view(frame_mm), Span<const PixelLabel>(labels.data(), labels.size()), rays,
              artseg::cloud::LabelSettings{}, reference.cloud, part, part_bounds(reference.cloud, part, 0.03f),
              artseg::geometry::RigidMotion{}, 0.03f, Span<uint8_t>(out.data(), out.size()));
    return out;
  }
};

}  // namespace

TEST_CASE("part mask: the part seen under the grown person mask is the part; the hand in front is not") {
  const DoorBehindHand scene;
  const std::vector<uint8_t> mask = scene.mask();
  size_t under_person = 0;
  for (int v = scene.hand_v - 14; v <= scene.hand_v + 14; ++v) {
    for (int u = scene.hand_u - 14; u <= scene.hand_u + 14; ++u) {
      const size_t k = scene.index(u, v);
      const int du = std::abs(u - scene.hand_u), dv = std::abs(v - scene.hand_v);
      INFO("pixel " << u << ", " << v);
      if (du <= 4 && dv <= 4) {
        CHECK(mask[k] == 0);  // the hand: within tau of the door, off its surface
      } else {
        CHECK(mask[k] == 255);  // the door, wherever the person mask lies over it
        if (scene.labels[k] == PixelLabel::kPerson) ++under_person;
      }
    }
  }
  CHECK(under_person == 29 * 29 - 9 * 9);  // the hand grown by 6 + 4 px on each side
}
