#include <catch2/catch.hpp>

#include <vector>

#include "cloud/depth_table.hpp"
#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "support/test_camera.hpp"
#include "track/hand_track.hpp"
#include "track/person_proxy.hpp"

using namespace artseg;
using namespace artseg::track;

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kFocalPx = 50.0;  // 3 cm a pixel at 1.5 m

size_t at(int u, int v) { return static_cast<size_t>(v * kWidth + u); }

// A wall at 2.0 m (the background); in the frame a panel at 1.5 m over
// u in [36, 60), v in [8, 40), and an arm strip at the panel's depth (so the
// depth alone cannot tell them apart) over u in [2, 36), v in [20, 28), that
// touches the panel where the hand grips it: wrist (35.4, 24), fingers on the panel.
struct Scene {
  geometry::PinholeCamera camera = test::centred_camera(kWidth, kHeight, kFocalPx);
  std::vector<uint16_t> background_mm = std::vector<uint16_t>(kWidth * kHeight, 2000);
  std::vector<uint16_t> frame_mm = std::vector<uint16_t>(kWidth * kHeight, 2000);
  std::vector<cloud::Vec2f> ray_storage = std::vector<cloud::Vec2f>(kWidth * kHeight);
  std::vector<float> table_storage = std::vector<float>(cloud::DepthTable::kEntries);
  std::vector<cloud::PixelLabel> labels = std::vector<cloud::PixelLabel>(kWidth * kHeight);
  std::vector<cloud::VoxelScratch::Sample> queue = std::vector<cloud::VoxelScratch::Sample>(kWidth * kHeight);
  std::vector<uint8_t> mask = std::vector<uint8_t>(kWidth * kHeight, 7);
  cloud::RayTable rays;
  cloud::DepthTable table;
  cloud::LabelSettings label_settings;
  HandObservation hand;

  Scene() {
    for (int v = 8; v < 40; ++v) {
      for (int u = 36; u < 60; ++u) frame_mm[at(u, v)] = 1500;
    }
    for (int v = 20; v < 28; ++v) {
      for (int u = 2; u < 36; ++u) frame_mm[at(u, v)] = 1500;
    }
    rays.build(camera, Span<cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
    table.build(0.001, label_settings, Span<float>(table_storage.data(), table_storage.size()));
    std::vector<uint8_t> scratch(kWidth * kHeight);
    cloud::label_pixels(depth(), background(), cloud::MaskView{}, label_settings,
                        Span<uint8_t>(scratch.data(), scratch.size()),
                        Span<cloud::PixelLabel>(labels.data(), labels.size()));
    // The wrist, then four keypoints on each of five fingers fanning over the panel.
    place(0, 35.4, 24.0);
    for (int finger = 0; finger < 5; ++finger) {
      for (int joint = 0; joint < 4; ++joint) {
        place(1 + 4 * finger + joint, 37.0 + 2.0 * joint, 21.0 + 1.5 * finger);
      }
    }
    hand.detected = true;
  }
  void place(int keypoint, double u, double v) {
    hand.keypoints_m[static_cast<size_t>(keypoint)] = camera.back_project(u, v, 1.5);
    hand.valid[static_cast<size_t>(keypoint)] = true;
  }
  cloud::DepthView depth() const { return {frame_mm.data(), kWidth, kHeight, kWidth, 0.001}; }
  cloud::DepthView background() const { return {background_mm.data(), kWidth, kHeight, kWidth, 0.001}; }
  size_t run(const PersonProxySettings& settings) {
    const PersonProxyInput input{depth(), background(),
                                 Span<const cloud::PixelLabel>(labels.data(), labels.size()), &rays, &table};
    return person_proxy(input, hand, settings, Span<cloud::VoxelScratch::Sample>(queue.data(), queue.size()),
                        Span<uint8_t>(mask.data(), mask.size()));
  }
  size_t count(int u0, int u1, int v0, int v1) const {
    size_t n = 0;
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) n += mask[at(u, v)] != 0 ? 1u : 0u;
    }
    return n;
  }
};

}  // namespace

TEST_CASE("person proxy: the arm is the person, the gripped panel and the wall are not") {
  Scene scene;
  const size_t n = scene.run(PersonProxySettings{});
  const size_t arm = scene.count(2, 36, 20, 28);
  CHECK(arm == 34u * 8u);  // the whole strip, to its far end 1 m from the wrist
  CHECK(scene.count(36, 60, 8, 40) == 0u);  // the panel
  CHECK(n == arm);  // nothing else: the wall is static
  for (uint8_t m : scene.mask) CHECK((m == 0 || m == 1));
}

TEST_CASE("person proxy: without the hand's keep-out zone the growth crosses the grip into the panel") {
  Scene scene;
  PersonProxySettings settings;
  settings.finger_keep_out_m = 0.0;
  settings.hand_keep_out_m = 0.0;
  scene.run(settings);
  CHECK(scene.count(36, 60, 8, 40) == 24u * 32u);
}

TEST_CASE("person proxy: a depth step stops the growth") {
  Scene scene;
  // The far half of the arm 5 cm behind the near half.
  for (int v = 20; v < 28; ++v) {
    for (int u = 2; u < 18; ++u) scene.frame_mm[at(u, v)] = 1550;
  }
  scene.run(PersonProxySettings{});
  CHECK(scene.count(18, 36, 20, 28) == 18u * 8u);
  CHECK(scene.count(2, 18, 20, 28) == 0u);
}

TEST_CASE("person proxy: no wrist or no finger keypoint, no proxy") {
  Scene scene;
  scene.hand.valid[0] = false;
  CHECK(scene.run(PersonProxySettings{}) == 0u);
  CHECK(scene.count(0, kWidth, 0, kHeight) == 0u);
  Scene other;
  for (size_t l = 1; l < 21; ++l) other.hand.valid[l] = false;
  CHECK(other.run(PersonProxySettings{}) == 0u);
  CHECK(other.count(0, kWidth, 0, kHeight) == 0u);
}
