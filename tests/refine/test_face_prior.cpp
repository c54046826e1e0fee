#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "refine/face_prior.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using artseg::refine::apply_face_prior;
using artseg::refine::FacePriorSettings;

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// A drawer front facing the camera (normal -z), 40 x 20 cm on a 1 cm grid,
// its normals tilted by up to 5 degrees (noise), with a handle whose normals
// point up and down; all of it segmented.
struct Front {
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  Front() {
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 20; ++j) {
        const double tilt = 5.0 * kDegToRad * std::sin(0.7 * i + 1.3 * j);
        const Vec3f n = Vec3(std::sin(tilt), 0.3 * std::sin(tilt), -std::cos(tilt)).normalized().cast<float>();
        reference.add(Vec3f(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), 2.0f), n, false);
      }
    }
    for (int i = 0; i < 10; ++i) {  // the handle's top and bottom
      reference.add(Vec3f(0.15f + 0.01f * static_cast<float>(i), 0.1f, 1.97f), Vec3f(0, -1, 0), false);
      reference.add(Vec3f(0.15f + 0.01f * static_cast<float>(i), 0.11f, 1.97f), Vec3f(0, 1, 0), false);
    }
    reference.finish(0.01f);
    flags.assign(reference.positions.size(), 1);
  }
  // The front's normal as the test computes it: the mean of the front's normals.
  Vec3 face_normal() const {
    Vec3 sum = Vec3::Zero();
    for (size_t k = 0; k < 800; ++k) sum += reference.normals[k].cast<double>();
    return sum.normalized();
  }
};

artseg::align::JointEstimate pulled(const Vec3& direction) {
  artseg::align::JointEstimate e;
  e.joint = artseg::geometry::Joint::prismatic(direction.normalized());
  e.frame_count = 4;
  e.states_m_or_rad = {0.0, 0.1, 0.2, 0.3};
  return e;
}

}  // namespace

TEST_CASE("face prior: a pull estimated 8 degrees off the front's normal becomes the normal") {
  const Front front;
  const double off = 8.0 * kDegToRad;
  artseg::align::JointEstimate e = pulled(Vec3(std::sin(off), 0.0, -std::cos(off)));
  const auto outcome = apply_face_prior(front.reference.cloud, Span<const uint8_t>(front.flags.data(), front.flags.size()),
                                        FacePriorSettings{}, e);
  CHECK(outcome.applied);
  CHECK(outcome.angle_rad == Approx(off).margin(0.3 * kDegToRad));
  // The trimmed mean leaves the handle out: the direction is the front's normal.
  CHECK(e.joint.direction.dot(front.face_normal()) > std::cos(0.05 * kDegToRad));
  CHECK(e.joint.direction.z() < 0.0);  // still along the opening (toward the camera)
  CHECK(e.states_m_or_rad[3] == Approx(0.3 * std::cos(outcome.angle_rad)));
  CHECK(e.states_m_or_rad[0] == 0.0);
}

TEST_CASE("face prior: a panel sliding in its plane, a revolute joint, a part of many faces, off: unchanged") {
  Front front;
  const Span<const uint8_t> flags(front.flags.data(), front.flags.size());
  SECTION("sliding along the face") {
    artseg::align::JointEstimate e = pulled(Vec3(1.0, 0.0, -0.2));
    const Vec3 before = e.joint.direction;
    CHECK_FALSE(apply_face_prior(front.reference.cloud, flags, FacePriorSettings{}, e).applied);
    CHECK(e.joint.direction == before);
    CHECK(e.states_m_or_rad[3] == 0.3);
  }
  SECTION("revolute") {
    artseg::align::JointEstimate e = pulled(Vec3(0, 0, -1));
    e.joint = artseg::geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(0, 0, 2));
    CHECK_FALSE(apply_face_prior(front.reference.cloud, flags, FacePriorSettings{}, e).applied);
  }
  SECTION("off") {
    artseg::align::JointEstimate e = pulled(Vec3(0.1, 0, -1));
    FacePriorSettings off;
    off.enabled = false;
    CHECK_FALSE(apply_face_prior(front.reference.cloud, flags, off, e).applied);
  }
  SECTION("no face: half the part faces the camera, half faces up") {
    for (size_t k = 0; k < 400; ++k) front.reference.normals[k] = Vec3f(0, -1, 0);
    front.reference.finish(0.01f);
    artseg::align::JointEstimate e = pulled(Vec3(0.1, 0, -1));
    CHECK_FALSE(apply_face_prior(front.reference.cloud, flags, FacePriorSettings{}, e).applied);
  }
}
