// The ICP's visibility check (IcpSchedule::hidden_margin_m) on a constructed
// drawer set into a cabinet: its front flush with the cabinet face in the
// reference, pulled 20 cm toward the camera in frame 1, where its left side
// shows. Moved back, the side lies inside the cabinet, hidden behind its face.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "align/icp.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::align;
using artseg::geometry::Joint;
using artseg::geometry::JointType;

namespace {

constexpr float kFaceZ = 2.0f;   // the cabinet face and the drawer's front at state 0
constexpr double kState = 0.2;   // frame 1's pull
constexpr float kStep = 0.02f;

constexpr int kSideRows = 9;     // the side's rows of points, 2 cm apart, from the front back
bool in_drawer(float x, float y) { return x > 0.29f && x < 0.71f && y > -0.11f && y < 0.11f; }

struct DrawerScene {
  artseg::test::OwnedCloud reference, pulled;
  std::vector<uint32_t> front_queries, side_queries;
  artseg::geometry::PinholeCamera camera;
  std::vector<uint16_t> reference_depth;  // the flat face: 2 m at every pixel
  std::vector<AlignFrame> frames;

  DrawerScene() {
    camera.width = 64;
    camera.height = 48;
    camera.fx = camera.fy = 50.0;
    camera.cx = 32.0;
    camera.cy = 24.0;
    reference_depth.assign(static_cast<size_t>(camera.width * camera.height), 2000);
    const Vec3f toward_camera(0.0f, 0.0f, -1.0f);
    for (int i = -30; i <= 50; ++i) {
      for (int j = -20; j <= 20; ++j) {
        const float x = static_cast<float>(i) * kStep, y = static_cast<float>(j) * kStep;
        reference.add(Vec3f(x, y, kFaceZ), toward_camera, in_drawer(x, y));
        if (in_drawer(x, y)) {
          front_queries.push_back(static_cast<uint32_t>(pulled.positions.size()));
          pulled.add(Vec3f(x, y, kFaceZ - static_cast<float>(kState)), toward_camera, true);
        } else {
          pulled.add(Vec3f(x, y, kFaceZ), toward_camera, false);
        }
      }
    }
    // The left side (x = 0.3, facing the camera at x = 0), from the front back to the face.
    for (int j = -5; j <= 5; ++j) {
      for (int row = 1; row <= kSideRows; ++row) {
        const float y = static_cast<float>(j) * kStep;
        const float z = kFaceZ - static_cast<float>(kState) + static_cast<float>(row) * kStep;
        side_queries.push_back(static_cast<uint32_t>(pulled.positions.size()));
        pulled.add(Vec3f(0.3f, y, z), Vec3f(-1.0f, 0.0f, 0.0f), true);
      }
    }
    reference.finish();
    pulled.finish();
    frames.resize(2);
    frames[0].cloud = &reference.cloud;
    frames[0].camera = &camera;
    frames[0].depth = artseg::cloud::DepthView{reference_depth.data(), camera.width, camera.height,
                                               static_cast<size_t>(camera.width), 0.001};
    frames[1].cloud = &pulled.cloud;
  }
};

JointEstimate pulled_by(double state) {
  JointEstimate e;
  e.joint = Joint::prismatic(Vec3(0.0, 0.0, -1.0));
  e.frame_count = 2;
  e.states_m_or_rad[1] = state;
  return e;
}

// The pairs the given queries of frame 1 make with the reference.
size_t pairs_of(DrawerScene& scene, const std::vector<uint32_t>& queries, const JointEstimate& estimate,
                const JointEstimate* visibility) {
  scene.frames[1].queries = Span<const uint32_t>(queries.data(), queries.size());
  std::vector<Correspondence> buffer(10000);
  bool truncated = false;
  const size_t count = associate(Span<const AlignFrame>(scene.frames.data(), scene.frames.size()), estimate,
                                 false, 0.5, 0.2f, true, Span<Correspondence>(buffer.data(), buffer.size()),
                                 &truncated, visibility, IcpSchedule{}.hidden_margin_m);
  REQUIRE_FALSE(truncated);
  return count;
}

}  // namespace

TEST_CASE("the pulled drawer's side, moved back inside the cabinet, pairs with nothing; its front does") {
  DrawerScene scene;
  const JointEstimate truth = pulled_by(kState);
  // Without the check, every side point finds the cabinet face in front of it.
  CHECK(pairs_of(scene, scene.side_queries, truth, nullptr) == scene.side_queries.size());
  // With it, only the side's points within the margin behind the face remain:
  // moved back, the row next to the front lands 2 cm behind it, the others
  // 4 to 18 cm.
  const size_t per_row = scene.side_queries.size() / kSideRows;
  CHECK(pairs_of(scene, scene.side_queries, truth, &truth) == per_row);
  CHECK(pairs_of(scene, scene.front_queries, truth, &truth) == scene.front_queries.size());
}

TEST_CASE("the visibility is judged under the fixed estimate, not the one being solved") {
  DrawerScene scene;
  const JointEstimate truth = pulled_by(kState);
  // A state 10 cm too large moves the front behind the cabinet face: judged
  // under the solved estimate its pairs would be dropped, and nothing would
  // pull the state back. Judged under the start (here the truth) they stay.
  const JointEstimate overshoot = pulled_by(kState + 0.1);
  CHECK(pairs_of(scene, scene.front_queries, overshoot, &truth) == scene.front_queries.size());
  CHECK(pairs_of(scene, scene.front_queries, overshoot, &overshoot) == 0);
}
