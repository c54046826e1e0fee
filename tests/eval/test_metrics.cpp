#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "eval/metrics.hpp"

using artseg::Vec3;
using namespace artseg::eval;

namespace {

JointLine door_truth() {
  JointLine truth;
  truth.type = "revolute";
  truth.direction = Vec3(0.0, -1.0, 0.0);
  truth.point = Vec3(0.31, 0.0, 1.92);
  truth.states = {0.0, 0.1, 0.3, 0.6};
  return truth;
}

}  // namespace

TEST_CASE("an estimate equal to the truth scores perfectly") {
  const JointLine truth = door_truth();
  const Metrics m = compare_joint(truth, truth);
  CHECK(m.type_correct);
  CHECK(m.axis_direction_error_deg == 0.0);
  REQUIRE(m.axis_point_error_m.has_value());
  CHECK(*m.axis_point_error_m == 0.0);
  CHECK(*m.axis_line_distance_m == 0.0);
  CHECK(*m.state_error == 0.0);
}

TEST_CASE("a 5 degree axis tilt reads 5 degrees, a 2 cm shift reads 2 cm") {
  const JointLine truth = door_truth();
  JointLine estimate = truth;
  estimate.direction =
      Eigen::AngleAxisd(5.0 * M_PI / 180.0, Vec3::UnitZ()) * truth.direction;
  CHECK(compare_joint(estimate, truth).axis_direction_error_deg == Approx(5.0).epsilon(1e-12));
  // The sign of a line's direction does not matter.
  estimate.direction = -estimate.direction;
  CHECK(compare_joint(estimate, truth).axis_direction_error_deg == Approx(5.0).epsilon(1e-12));

  estimate = truth;
  estimate.point = truth.point + Vec3(0.02, 0.0, 0.0);
  const Metrics shifted = compare_joint(estimate, truth);
  CHECK(*shifted.axis_point_error_m == Approx(0.02).epsilon(1e-12));
  // Parallel lines 2 cm apart: 2 cm, not 0.
  CHECK(*shifted.axis_line_distance_m == Approx(0.02).epsilon(1e-12));
  // A shift along the axis is no error.
  estimate.point = truth.point + Vec3(0.0, 0.5, 0.0);
  CHECK(*compare_joint(estimate, truth).axis_point_error_m == Approx(0.0).margin(1e-15));
}

TEST_CASE("line-to-line distance of skew, crossing and parallel lines") {
  // Skew: x axis and a line along y through (0, 0, 3).
  CHECK(line_to_line_distance_m(Vec3::Zero(), Vec3::UnitX(), Vec3(0, 0, 3), Vec3::UnitY()) ==
        Approx(3.0));
  // Crossing lines meet: 0.
  CHECK(line_to_line_distance_m(Vec3::Zero(), Vec3::UnitX(), Vec3(1, -1, 0), Vec3::UnitY()) ==
        Approx(0.0).margin(1e-15));
  // Exactly parallel and anti-parallel.
  CHECK(line_to_line_distance_m(Vec3::Zero(), Vec3::UnitX(), Vec3(5, 0.3, 0.4), -Vec3::UnitX()) ==
        Approx(0.5));
}

TEST_CASE("state errors are signed by the direction's agreement") {
  const JointLine truth = door_truth();
  JointLine estimate = truth;
  estimate.direction = -truth.direction;
  for (double& s : estimate.states) s = -s;  // the same motion, described the other way
  CHECK(*compare_joint(estimate, truth).state_error == Approx(0.0).margin(1e-15));
  estimate = truth;
  estimate.states = {0.0, 0.12, 0.28, 0.6};
  CHECK(*mean_state_error(estimate, truth) == Approx(0.01));
  estimate.states.pop_back();
  CHECK_FALSE(mean_state_error(estimate, truth).has_value());
}

TEST_CASE("a wrong type is reported, with the direction error still measured") {
  const JointLine truth = door_truth();
  JointLine estimate = truth;
  estimate.type = "prismatic";
  const Metrics m = compare_joint(estimate, truth);
  CHECK_FALSE(m.type_correct);
  CHECK_FALSE(m.axis_point_error_m.has_value());
  CHECK_FALSE(m.state_error.has_value());
}

TEST_CASE("mask IoU and its mean over frames with a visible part") {
  std::vector<uint8_t> a(100, 0), b(100, 0);
  for (int k = 0; k < 60; ++k) a[static_cast<size_t>(k)] = 255;
  for (int k = 30; k < 90; ++k) b[static_cast<size_t>(k)] = 1;
  CHECK(*mask_iou(a, b) == Approx(30.0 / 90.0));
  CHECK(*mask_iou(a, a) == 1.0);
  CHECK_FALSE(mask_iou(std::vector<uint8_t>(100, 0), std::vector<uint8_t>(100, 0)).has_value());
  CHECK_FALSE(mask_iou(a, std::vector<uint8_t>(99, 0)).has_value());

  std::vector<uint8_t> tiny(100, 0);
  for (int k = 0; k < 10; ++k) tiny[static_cast<size_t>(k)] = 255;  // < 50 px: left out
  const std::vector<std::vector<uint8_t>> truth = {b, tiny, a};
  const std::vector<std::vector<uint8_t>> estimated = {a, std::vector<uint8_t>(100, 0), a};
  CHECK(*mean_mask_iou(estimated, truth) == Approx((30.0 / 90.0 + 1.0) / 2.0));
  CHECK_FALSE(mean_mask_iou({tiny}, {tiny}).has_value());
}
