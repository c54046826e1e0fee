#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "artseg/artseg.h"
#include "support/mini_scene.hpp"

using artseg::Vec3;
using artseg::test::MiniScene;

namespace {

double angle_deg(const double* a, const Vec3& b) {
  const Vec3 va(a[0], a[1], a[2]);
  return std::acos(std::min(1.0, std::abs(va.normalized().dot(b.normalized())))) * 180.0 / M_PI;
}

struct Run {
  artseg_status status = ARTSEG_ERR_INTERNAL;
  artseg_result_t result{};
  std::vector<double> states;
  double mean_iou = 0.0;
};

Run run(const MiniScene& scene, const std::vector<double>& states) {
  Run out;
  const artseg_camera_t camera = artseg::test::to_c_camera(scene.camera);
  artseg_estimator* estimator = nullptr;
  REQUIRE(artseg_create(nullptr, &camera, nullptr, 0, &estimator) == ARTSEG_OK);
  std::vector<uint16_t> depth;
  std::vector<uint8_t> part;
  scene.render(0.0, depth, part);
  REQUIRE(artseg_set_background(estimator, depth.data(), camera.width) == ARTSEG_OK);
  std::vector<std::vector<uint8_t>> truth;
  for (double s : states) {
    scene.render(s, depth, part);
    truth.push_back(part);
    const std::vector<float> keypoints = scene.keypoints(s);
    REQUIRE(artseg_push_frame(estimator, depth.data(), camera.width, keypoints.data(), nullptr, 0, 0.0) ==
            ARTSEG_OK);
  }
  out.status = artseg_estimate(estimator, &out.result);
  if (out.status == ARTSEG_OK) {
    double iou_sum = 0.0;
    int iou_frames = 0;
    std::vector<uint8_t> mask(camera.width * camera.height);
    for (size_t k = 0; k < states.size(); ++k) {
      double state = 0.0;
      REQUIRE(artseg_frame_state(estimator, k, &state) == ARTSEG_OK);
      out.states.push_back(state);
      if (artseg_frame_mask(estimator, k, mask.data(), camera.width) != ARTSEG_OK) continue;
      size_t inter = 0, uni = 0, truth_px = 0;
      for (size_t p = 0; p < mask.size(); ++p) {
        inter += (mask[p] && truth[k][p]) ? 1u : 0u;
        uni += (mask[p] || truth[k][p]) ? 1u : 0u;
        truth_px += truth[k][p] ? 1u : 0u;
      }
      if (truth_px >= 50) {
        iou_sum += static_cast<double>(inter) / static_cast<double>(uni);
        ++iou_frames;
      }
    }
    out.mean_iou = iou_frames > 0 ? iou_sum / iou_frames : 0.0;
  }
  artseg_destroy(estimator);
  return out;
}

}  // namespace

TEST_CASE("end to end: a drawer set flush in a large flat face (the authors' failure case)") {
  const MiniScene scene = artseg::test::flush_drawer(Vec3(0.1, 0.0, -1.0));
  const std::vector<double> states = artseg::test::eased_profile(0.25, 14);
  const Run r = run(scene, states);
  REQUIRE(r.status == ARTSEG_OK);
  INFO("direction error " << angle_deg(r.result.axis_direction, scene.joint.direction) << " deg, IoU "
                          << r.mean_iou << ", segmented " << r.result.segmented_points);
  CHECK(r.result.type == ARTSEG_JOINT_PRISMATIC);
  CHECK(angle_deg(r.result.axis_direction, scene.joint.direction) < 2.0);
  const double sign = Vec3(r.result.axis_direction[0], r.result.axis_direction[1], r.result.axis_direction[2])
                              .dot(scene.joint.direction) > 0 ? 1.0 : -1.0;
  for (size_t k = 0; k < states.size(); ++k) CHECK(sign * r.states[k] == Approx(states[k]).margin(0.01));
  CHECK(r.mean_iou > 0.8);
  CHECK(r.result.frames_used > 3);
  CHECK(r.result.frames_used <= 15);
}

TEST_CASE("end to end: a cabinet door on a vertical hinge") {
  const MiniScene scene = artseg::test::cabinet_door();
  const std::vector<double> states = artseg::test::eased_profile(1.0, 14);
  const Run r = run(scene, states);
  REQUIRE(r.status == ARTSEG_OK);
  const Vec3 direction(r.result.axis_direction[0], r.result.axis_direction[1], r.result.axis_direction[2]);
  const Vec3 point(r.result.axis_point[0], r.result.axis_point[1], r.result.axis_point[2]);
  const Vec3 offset = scene.joint.point - point;
  const double axis_distance = (offset - offset.dot(direction) * direction).norm();
  INFO("direction error " << angle_deg(r.result.axis_direction, scene.joint.direction) << " deg, axis "
                          << axis_distance << " m, IoU " << r.mean_iou);
  CHECK(r.result.type == ARTSEG_JOINT_REVOLUTE);
  CHECK(angle_deg(r.result.axis_direction, scene.joint.direction) < 2.0);
  CHECK(axis_distance < 0.02);
  const double sign = direction.dot(scene.joint.direction) > 0 ? 1.0 : -1.0;
  for (size_t k = 0; k < states.size(); ++k) CHECK(sign * r.states[k] == Approx(states[k]).margin(0.035));
  CHECK(r.mean_iou > 0.8);
}
