#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cloud/labels.hpp"
#include "segment/mask_state.hpp"
#include "panel_reference.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A door panel 2 m in front of the camera before a wall at 3 m, hinged at its
// left edge about the vertical; the reference points (1 cm grid) are its
// front face at state 0, flagged as the part, and the wall, not flagged. The
// frame is rendered at 30 degrees.
struct SwungPanel {
  artseg::test::MiniScene scene;
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags, unused;
  std::vector<uint16_t> background_mm, frame_mm;
  std::vector<artseg::cloud::PixelLabel> labels;
  double true_state = 30.0 * kDeg;

  explicit SwungPanel(artseg::geometry::Joint joint =
                          artseg::geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(-0.25, 0, 2.0)),
                      double state = 30.0 * kDeg)
      : true_state(state) {
    scene.camera = artseg::test::mini_camera();
    scene.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});
    scene.boxes.push_back({Vec3(0, 0, 2.002), Vec3(0.25, 0.25, 0.002), true});
    scene.joint = joint;
    artseg::test::add_panel_and_wall(reference, flags, 30, 0.04f);
    reference.finish(0.01f);
    scene.render(0.0, background_mm, unused);
    scene.render(true_state, frame_mm, unused);
    const auto pixels = frame_mm.size();
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(background_mm), artseg::cloud::MaskView{},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<artseg::cloud::PixelLabel>(labels.data(), labels.size()));
  }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), scene.camera.width, scene.camera.height,
                                    static_cast<size_t>(scene.camera.width), 0.001};
  }
  double state_for_mask(double reported, const MaskStateSettings& settings = MaskStateSettings{}) const {
    return mask_state(scene.camera, view(frame_mm),
                      Span<const artseg::cloud::PixelLabel>(labels.data(), labels.size()),
                      artseg::cloud::LabelSettings{}, reference.cloud, Span<const uint8_t>(flags.data(), flags.size()),
                      scene.joint, reported, settings);
  }
};

}  // namespace

TEST_CASE("mask state: a reported state 8 or 10 degrees off is replaced by one near the true state") {
  const SwungPanel p;
  for (double error_deg : {-10.0, -8.0, 8.0, 10.0}) {
    const double m = p.state_for_mask(p.true_state + error_deg * kDeg);
    INFO("error " << error_deg << " deg, mask state " << m / kDeg << " deg");
    CHECK(std::abs(m - p.true_state) <= 0.5 * kDeg);
  }
}

TEST_CASE("mask state: a right reported state, or a scan that is off, keeps the reported state") {
  const SwungPanel p;
  CHECK(p.state_for_mask(p.true_state) == p.true_state);
  CHECK(p.state_for_mask(p.true_state + 0.1 * kDeg) == p.true_state + 0.1 * kDeg);  // within the margin
  MaskStateSettings off;
  off.enabled = false;
  CHECK(p.state_for_mask(p.true_state + 8.0 * kDeg, off) == p.true_state + 8.0 * kDeg);
}

TEST_CASE("mask state: prismatic joints keep the reported state unless enabled, then it is found") {
  const SwungPanel p(artseg::geometry::Joint::prismatic(Vec3(0, 0, -1)), 0.2);
  CHECK(p.state_for_mask(0.24) == 0.24);
  MaskStateSettings on;
  on.prismatic = true;
  CHECK(std::abs(p.state_for_mask(0.24, on) - 0.2) <= 0.003);
}

TEST_CASE("mask state: max_points above kMaxScoredPoints scores kMaxScoredPoints at most") {
  const SwungPanel p;
  const double reported = p.true_state + 8.0 * kDeg;
  MaskStateSettings many;
  many.max_points = 1000000;
  MaskStateSettings capped;
  capped.max_points = kMaxScoredPoints;
  CHECK(p.state_for_mask(reported, many) == p.state_for_mask(reported, capped));
  CHECK(std::abs(p.state_for_mask(reported, many) - p.true_state) <= 0.5 * kDeg);
}
