#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "track/hand_track.hpp"
#include "support/test_camera.hpp"

using artseg::Vec3;
using namespace artseg::track;
using artseg::cloud::DepthView;
using artseg::cloud::MaskView;

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

artseg::geometry::PinholeCamera small_camera() { return artseg::test::centred_camera(kWidth, kHeight, 50.0); }

// A wall at 2.0 m with a hand-sized patch at 1.2 m over u in [20, 44), v in [14, 34).
struct Scene {
  std::vector<uint16_t> depth_mm = std::vector<uint16_t>(kWidth * kHeight, 2000);
  std::vector<uint8_t> person = std::vector<uint8_t>(kWidth * kHeight, 0);
  Scene() {
    for (int v = 14; v < 34; ++v) {
      for (int u = 20; u < 44; ++u) {
        depth_mm[static_cast<size_t>(v * kWidth + u)] = 1200;
        person[static_cast<size_t>(v * kWidth + u)] = 255;
      }
    }
  }
  DepthView depth() const { return {depth_mm.data(), kWidth, kHeight, kWidth, 0.001}; }
  MaskView mask() const { return {person.data(), kWidth, kHeight, kWidth}; }
};

// 21 keypoints on a grid inside the hand patch, confidence 0.8.
std::vector<float> hand_keypoints() {
  std::vector<float> uvc;
  for (int k = 0; k < kHandKeypoints; ++k) {
    uvc.push_back(24.0f + static_cast<float>(k % 7) * 2.5f);
    uvc.push_back(18.0f + static_cast<float>(k / 7) * 5.0f);
    uvc.push_back(0.8f);
  }
  return uvc;
}

}  // namespace

TEST_CASE("hand position is the centroid of the back-projected keypoints") {
  const Scene scene;
  const std::vector<float> uvc = hand_keypoints();
  const HandObservation hand =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, HandTrackSettings{});
  REQUIRE(hand.detected);
  CHECK(hand.valid_count == 21);
  Vec3 expected = Vec3::Zero();
  for (int k = 0; k < kHandKeypoints; ++k) {
    const auto i = static_cast<size_t>(k);
    const Vec3 p = small_camera().back_project(uvc[3 * i], uvc[3 * i + 1], 1.2);
    CHECK((hand.keypoints_m[i] - p).norm() == Approx(0.0).margin(1e-12));
    CHECK(hand.confidence[i] == 0.8f);
    expected += p / 21.0;
  }
  CHECK((hand.centroid_m - expected).norm() == Approx(0.0).margin(1e-12));
}

TEST_CASE("a thin finger whose pixel has no depth is recovered from its window") {
  Scene scene;
  std::vector<float> uvc = hand_keypoints();
  const int u = static_cast<int>(uvc[0]);
  const int v = static_cast<int>(uvc[1]);
  scene.depth_mm[static_cast<size_t>(v * kWidth + u)] = 0;
  const HandObservation hand =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, HandTrackSettings{});
  CHECK(hand.valid[0]);
  CHECK(hand.keypoints_m[0].z() == Approx(1.2));
}

TEST_CASE("keypoints on the wall behind the hand are rejected") {
  const Scene scene;
  std::vector<float> uvc = hand_keypoints();
  // Keypoint 20 (pinky tip) strays onto the wall, far from the patch.
  uvc[60] = 5.0f;
  uvc[61] = 5.0f;
  const HandObservation hand =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, HandTrackSettings{});
  CHECK_FALSE(hand.valid[20]);
  CHECK(hand.confidence[20] == 0.0f);
  CHECK(hand.valid_count == 20);
  CHECK(hand.detected);
  CHECK(hand.centroid_m.z() == Approx(1.2));
}

TEST_CASE("the person mask steers the look-up at the hand's edge") {
  const Scene scene;
  std::vector<float> uvc = hand_keypoints();
  // A keypoint on the patch's border: most of its window is wall.
  uvc[0] = 20.0f;
  uvc[1] = 14.0f;
  HandTrackSettings settings;
  settings.max_depth_deviation_m = 10.0;  // isolate the window effect
  const HandObservation without =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, settings);
  const HandObservation with =
      observe_hand(scene.depth(), small_camera(), uvc.data(), scene.mask(), settings);
  CHECK(without.keypoints_m[0].z() == Approx(2.0));
  CHECK(with.keypoints_m[0].z() == Approx(1.2));
}

TEST_CASE("invalid keypoints: zero or NaN confidence, NaN or outside coordinates") {
  const Scene scene;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> uvc = hand_keypoints();
  uvc[2] = 0.0f;                      // 0: not detected
  uvc[3 * 1 + 2] = nan;               // 1: NaN confidence
  uvc[3 * 2] = nan;                   // 2: NaN u
  uvc[3 * 3] = -4.0f;                 // 3: outside
  uvc[3 * 4 + 1] = 1e9f;              // 4: outside
  uvc[3 * 5 + 2] = -0.5f;             // 5: negative confidence
  uvc[3 * 6] = std::numeric_limits<float>::infinity();  // 6: infinite
  const HandObservation hand =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, HandTrackSettings{});
  for (int k = 0; k <= 6; ++k) CHECK_FALSE(hand.valid[static_cast<size_t>(k)]);
  CHECK(hand.valid_count == 14);
  CHECK(hand.detected);
}

TEST_CASE("fewer than 11 valid keypoints: not detected; all-zero depth: not detected") {
  const Scene scene;
  std::vector<float> uvc = hand_keypoints();
  for (int k = 0; k < 11; ++k) uvc[static_cast<size_t>(3 * k + 2)] = 0.0f;
  HandObservation hand =
      observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, HandTrackSettings{});
  CHECK(hand.valid_count == 10);
  CHECK_FALSE(hand.detected);

  const std::vector<uint16_t> zeros(kWidth * kHeight, 0);
  const DepthView empty{zeros.data(), kWidth, kHeight, kWidth, 0.001};
  const std::vector<float> all = hand_keypoints();
  hand = observe_hand(empty, small_camera(), all.data(), MaskView{}, HandTrackSettings{});
  CHECK_FALSE(hand.detected);
  CHECK(hand.valid_count == 0);
  hand = observe_hand(empty, small_camera(), nullptr, MaskView{}, HandTrackSettings{});
  CHECK_FALSE(hand.detected);
}

TEST_CASE("a stride larger than the width is honoured") {
  const Scene scene;
  const size_t stride = kWidth + 9;
  std::vector<uint16_t> padded(stride * kHeight, 7);  // padding holds garbage
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      padded[static_cast<size_t>(v) * stride + static_cast<size_t>(u)] =
          scene.depth_mm[static_cast<size_t>(v * kWidth + u)];
    }
  }
  const DepthView view{padded.data(), kWidth, kHeight, stride, 0.001};
  const std::vector<float> uvc = hand_keypoints();
  const HandObservation a = observe_hand(view, small_camera(), uvc.data(), MaskView{}, {});
  const HandObservation b = observe_hand(scene.depth(), small_camera(), uvc.data(), MaskView{}, {});
  CHECK((a.centroid_m - b.centroid_m).norm() == 0.0);
}
