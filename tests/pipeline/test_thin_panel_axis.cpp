// The axis of a thin flat part along the part's own normal (issue 4's ~3 cm on the
// catalog's doors, lids and ovens): a shift d there moves the part's face by only
// d (1 - cos m), so the refinement must not pair a reference point with a frame
// in which its face has turned away from the camera (it would meet the panel's
// other face, a thickness away) nor with what hides it. A 2 cm cabinet door opened
// past 90 degrees shows its back in the last frames.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"

using artseg::Vec3;

namespace {

struct AxisError {
  double direction_deg = 0.0;
  double point_m = 0.0;
};

AxisError estimate_axis(const artseg::test::MiniScene& scene, const std::vector<double>& states) {
  const artseg_camera_t camera = artseg::test::to_c_camera(scene.camera);
  artseg_estimator* estimator = nullptr;
  REQUIRE(artseg_create(nullptr, &camera, nullptr, 0, &estimator) == ARTSEG_OK);
  std::vector<uint16_t> depth;
  std::vector<uint8_t> part;
  scene.render(0.0, depth, part);
  REQUIRE(artseg_set_background(estimator, depth.data(), camera.width) == ARTSEG_OK);
  for (double s : states) {
    scene.render(s, depth, part);
    const std::vector<float> keypoints = scene.keypoints(s);
    REQUIRE(artseg_push_frame(estimator, depth.data(), camera.width, keypoints.data(), nullptr, 0, 0.0) == ARTSEG_OK);
  }
  artseg_result_t result{};
  const artseg_status status = artseg_estimate(estimator, &result);
  artseg_destroy(estimator);
  REQUIRE(status == ARTSEG_OK);
  REQUIRE(result.type == ARTSEG_JOINT_REVOLUTE);
  const Vec3 direction = Vec3(result.axis_direction[0], result.axis_direction[1], result.axis_direction[2]).normalized();
  const Vec3 point(result.axis_point[0], result.axis_point[1], result.axis_point[2]);
  // As the evaluator measures it: the true axis point nearest the handle, to the estimated line.
  const Vec3 truth_point = scene.joint.point + (scene.handle_m - scene.joint.point).dot(scene.joint.direction) * scene.joint.direction;
  const Vec3 offset = truth_point - point;
  AxisError e;
  e.direction_deg = std::acos(std::min(1.0, std::abs(direction.dot(scene.joint.direction)))) * 180.0 / M_PI;
  e.point_m = (offset - offset.dot(direction) * direction).norm();
  return e;
}

}  // namespace

// Measured (x86-64): opened 1.8 rad: 2.1 cm (39.4 cm before the refinement's
// facing, hiding and projective checks). 2.2 rad: see the known failure below.
TEST_CASE("a thin door opened until it shows its back: the axis stays near its hinge") {
  const artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const AxisError e = estimate_axis(scene, artseg::test::eased_profile(1.8, 14));
  INFO("opened 1.8 rad: direction error " << e.direction_deg << " deg, axis position error " << e.point_m << " m");
  CHECK(e.direction_deg < 1.0);
  CHECK(e.point_m < 0.025);  // inside issue 4's worst case (3 cm), not its 1 cm median
}

// Known failure: issue 4's 1 cm is not met at every opening. Opened 2.0 rad the
// axis is 7.4 cm off (39.5 cm before the checks): the back face is most of what
// the last frames see, the front face the reference shows is at grazing
// incidence there, and the alignment before the refinement is already off.
TEST_CASE("a thin door opened 2.0 rad: the axis within 1 cm", "[!shouldfail]") {
  const artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const AxisError e = estimate_axis(scene, artseg::test::eased_profile(2.0, 14));
  INFO("direction error " << e.direction_deg << " deg, axis position error " << e.point_m << " m");
  CHECK(e.point_m < 0.01);
}

// Known failure since session 8: opened 2.2 rad the axis was 0.69 cm off until the
// alignment's visibility check (align/icp.hpp, hidden_margin_m) stopped checking a
// revolute joint's all-pairs iterations (see run_pipeline): now 12.7 cm. The
// catalog's four takes are better that way (revolute axis worst 1.0-1.9 cm against
// 1.8-10.8 cm with the check all through); this door, no person and no mask, opened
// past 120 degrees, is not. Left visible here until both hold.
TEST_CASE("a thin door opened 2.2 rad: the axis within 1 cm", "[!shouldfail]") {
  const artseg::test::MiniScene scene = artseg::test::cabinet_door();
  const AxisError e = estimate_axis(scene, artseg::test::eased_profile(2.2, 14));
  INFO("direction error " << e.direction_deg << " deg, axis position error " << e.point_m << " m");
  CHECK(e.direction_deg < 1.0);
  CHECK(e.point_m < 0.01);
}
