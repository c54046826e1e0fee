// The ICP's mixed-pixel rule (IcpSchedule::depth_edge_jump_m) on a
// constructed depth row: a surface at 2.0 m, a step to 2.3 m with one mixed
// pixel between them (2.15 m, on neither surface), a spike, a hole.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "align/depth_edge.hpp"
#include "align/icp.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::align;

namespace {

constexpr float kJumpM = 0.05f;

struct DepthRow {
  artseg::geometry::PinholeCamera camera;
  //                            0     1     2     3     4     5  6     7     8     9    10
  std::vector<uint16_t> counts{2000, 2000, 2000, 2150, 2300, 2300, 0, 2300, 2300, 2420, 2300};
  artseg::cloud::DepthView depth;

  DepthRow() {
    camera.width = static_cast<int>(counts.size());
    camera.height = 1;
    camera.fx = camera.fy = 100.0;
    camera.cx = camera.cy = 0.0;
    depth = artseg::cloud::DepthView{counts.data(), camera.width, 1, counts.size(), 0.001};
  }
  // The point pixel u measured (or, where it has none, one at 2 m).
  Vec3f point(int u) const {
    const uint16_t c = counts[static_cast<size_t>(u)];
    const float z = c == 0 ? 2.0f : static_cast<float>(c) * 0.001f;
    return Vec3f(static_cast<float>(u) * z / 100.0f, 0.0f, z);
  }
};

}  // namespace

TEST_CASE("a pixel with no neighbour on its surface is mixed; the pixels on either side of the step are not") {
  const DepthRow row;
  CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, row.point(1), kJumpM));  // flat
  CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, row.point(2), kJumpM));  // the near side of the step
  CHECK(mixed_depth_pixel(&row.camera, row.depth, row.point(3), kJumpM));        // between the surfaces
  CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, row.point(4), kJumpM));  // the far side of the step
  CHECK(mixed_depth_pixel(&row.camera, row.depth, row.point(9), kJumpM));        // a spike 12 cm off its row
  // No depth at the pixel, or no measured neighbour: nothing says it is mixed.
  CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, row.point(6), kJumpM));
  CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, row.point(7), 0.001f));  // only neighbour 8, same depth
  // No image: no check.
  CHECK_FALSE(mixed_depth_pixel(nullptr, row.depth, row.point(3), kJumpM));
}

TEST_CASE("a query on a mixed pixel makes no pair; the others do") {
  const DepthRow row;
  artseg::test::OwnedCloud reference, moved;
  std::vector<uint32_t> queries;
  for (int u : {1, 2, 3, 4, 5}) {
    reference.add(row.point(u), Vec3f(0.0f, 0.0f, -1.0f), false);
    queries.push_back(static_cast<uint32_t>(moved.positions.size()));
    moved.add(row.point(u), Vec3f(0.0f, 0.0f, -1.0f), true);
  }
  reference.finish();
  moved.finish();
  std::vector<AlignFrame> frames(2);
  frames[0].cloud = &reference.cloud;
  frames[1].cloud = &moved.cloud;
  frames[1].queries = Span<const uint32_t>(queries.data(), queries.size());
  frames[1].camera = &row.camera;
  frames[1].depth = row.depth;
  JointEstimate estimate;
  estimate.joint = artseg::geometry::Joint::prismatic(Vec3(0.0, 0.0, -1.0));
  estimate.frame_count = 2;
  std::vector<Correspondence> buffer(64);
  const auto pairs = [&](double jump_m) {
    bool truncated = false;
    return associate(Span<const AlignFrame>(frames.data(), frames.size()), estimate, false, 0.5, 0.2f, false,
                     Span<Correspondence>(buffer.data(), buffer.size()), &truncated, nullptr, 0.0, jump_m);
  };
  CHECK(pairs(0.0) == 5);                          // off: every query pairs
  CHECK(pairs(static_cast<double>(kJumpM)) == 4);  // the mixed pixel 3 does not
  for (size_t k = 0; k < 4; ++k) CHECK(buffer[k].p_a_m.z() != Approx(2.15f));
}

TEST_CASE("queries screened once make the pairs that testing them in every association makes") {
  const DepthRow row;
  artseg::test::OwnedCloud reference, moved;
  std::vector<uint32_t> queries;
  for (int u : {1, 2, 3, 4, 5, 7, 9, 10}) {
    reference.add(row.point(u), Vec3f(0.0f, 0.0f, -1.0f), false);
    queries.push_back(static_cast<uint32_t>(moved.positions.size()));
    moved.add(row.point(u), Vec3f(0.0f, 0.0f, -1.0f), true);
  }
  reference.finish();
  moved.finish();
  std::vector<uint32_t> screened = queries;
  const size_t kept = drop_mixed_depth_queries(&row.camera, row.depth, moved.cloud,
                                               Span<uint32_t>(screened.data(), screened.size()), screened.size(),
                                               kJumpM);
  // Dropped: the mixed pixel 3, the spike 9, and 10 at the image's border,
  // judged on its one neighbour (the spike); kept: 1, 2, 4, 5, 7.
  CHECK(kept == 5);
  for (size_t k = 0; k < kept; ++k) {
    CHECK_FALSE(mixed_depth_pixel(&row.camera, row.depth, moved.positions[screened[k]], kJumpM));
  }
  std::vector<AlignFrame> frames(2);
  frames[0].cloud = &reference.cloud;
  frames[1].cloud = &moved.cloud;
  frames[1].camera = &row.camera;
  frames[1].depth = row.depth;
  JointEstimate estimate;
  estimate.joint = artseg::geometry::Joint::prismatic(Vec3(0.0, 0.0, -1.0));
  estimate.frame_count = 2;
  std::vector<Correspondence> tested(64), once(64);
  const auto pairs = [&](const std::vector<uint32_t>& q, size_t n, float screened_jump_m,
                         std::vector<Correspondence>& out) {
    frames[1].queries = Span<const uint32_t>(q.data(), n);
    frames[1].screened_jump_m = screened_jump_m;
    bool truncated = false;
    return associate(Span<const AlignFrame>(frames.data(), frames.size()), estimate, false, 0.5, 0.2f, false,
                     Span<Correspondence>(out.data(), out.size()), &truncated, nullptr, 0.0,
                     static_cast<double>(kJumpM));
  };
  const size_t n_tested = pairs(queries, queries.size(), 0.0f, tested);
  const size_t n_once = pairs(screened, kept, kJumpM, once);
  REQUIRE(n_tested == kept);
  // Queries screened under another jump are tested again under this one;
  // marked as screened under this jump, they are not tested: all of them pair.
  std::vector<Correspondence> other(64);
  CHECK(pairs(queries, queries.size(), 2.0f * kJumpM, other) == kept);
  CHECK(pairs(queries, queries.size(), kJumpM, other) == queries.size());
  REQUIRE(n_once == n_tested);
  for (size_t k = 0; k < n_once; ++k) {
    CHECK(once[k].p_a_m == tested[k].p_a_m);
    CHECK(once[k].q_b_m == tested[k].q_b_m);
    CHECK(once[k].weight == tested[k].weight);
  }
}

