// The pieces behind `artseg estimate --ply/--overlay` on constructed inputs,
// against direct formulas: the part moved back to the reference state, the
// axis segment, the pictured frames, the overlay's tint and prismatic arrow,
// and the PLY writer's checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "app/overlay.hpp"
#include "app/part_geometry.hpp"
#include "io/io_error.hpp"
#include "io/ply_file.hpp"
#include "port_test_support.hpp"
#include "support/test_camera.hpp"

using artseg::Vec3;
namespace app = artseg::app;
namespace geometry = artseg::geometry;
namespace io = artseg::io;

namespace {

constexpr int kW = 64;
constexpr int kH = 48;

// A wall at 2 m; the part: the mask rectangle u in [20, 40), v in [10, 30).
struct Frame {
  geometry::PinholeCamera camera = artseg::test::centred_camera(kW, kH, 50.0);
  io::DepthImage depth{kW, kH, std::vector<uint16_t>(kW * kH, 2000)};
  io::MaskImage mask{kW, kH, std::vector<uint8_t>(kW * kH, 0)};
  Frame() {
    for (int v = 10; v < 30; ++v) {
      for (int u = 20; u < 40; ++u) mask.values[static_cast<size_t>(v * kW + u)] = 255;
    }
    depth.counts[static_cast<size_t>(12 * kW + 22)] = 0;  // a part pixel without depth: no point
  }
};

}  // namespace

TEST_CASE("part points: moved back by T(J, state)^-1, one per mask pixel with a depth") {
  const Frame f;
  SECTION("prismatic: x - state * t") {
    const geometry::Joint joint = geometry::Joint::prismatic(Vec3(0.0, 0.6, -0.8));
    const app::PartPoints part = app::part_points_at_reference(f.camera, 0.001, f.depth, f.mask, nullptr, joint, 0.1);
    REQUIRE(part.points_m.size() == 20 * 20 - 1);
    REQUIRE(part.rgb.size() == part.points_m.size());
    size_t k = 0;
    double worst_m = 0.0;
    for (int v = 10; v < 30; ++v) {
      for (int u = 20; u < 40; ++u) {
        if (u == 22 && v == 12) continue;
        const Vec3 expected = f.camera.back_project(u, v, 2.0) - 0.1 * joint.direction;
        worst_m = std::max(worst_m, (part.points_m[k] - expected).norm());
        CHECK(part.rgb[k] == app::kPartRgb);
        ++k;
      }
    }
    CHECK(worst_m < 1e-12);
  }
  SECTION("revolute: moving the points forward again gives the frame's points") {
    const geometry::Joint joint = geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(-0.3, 0.0, 2.0));
    const app::PartPoints part = app::part_points_at_reference(f.camera, 0.001, f.depth, f.mask, nullptr, joint, 0.7);
    const std::vector<Vec3> seen = app::masked_points(f.camera, 0.001, f.depth, f.mask);
    REQUIRE(seen.size() == part.points_m.size());
    const geometry::RigidMotion T_frame_reference = geometry::joint_motion(joint, 0.7);
    double worst_m = 0.0;
    for (size_t k = 0; k < seen.size(); ++k) {
      worst_m = std::max(worst_m, (T_frame_reference.apply(part.points_m[k]) - seen[k]).norm());
    }
    CHECK(worst_m < 1e-12);
  }
  SECTION("colours come from the colour image") {
    io::ColorImage color{kW, kH, std::vector<uint8_t>(3 * kW * kH, 7)};
    color.rgb[3 * (10 * kW + 20)] = 200;
    const geometry::Joint joint = geometry::Joint::prismatic(Vec3(0, 0, -1));
    const app::PartPoints part = app::part_points_at_reference(f.camera, 0.001, f.depth, f.mask, &color, joint, 0.0);
    CHECK(part.rgb[0] == std::array<uint8_t, 3>{200, 7, 7});
    CHECK(part.rgb[1] == std::array<uint8_t, 3>{7, 7, 7});
  }
}

TEST_CASE("axis segment: prismatic from the centroid along t; revolute on the axis around the centroid's foot") {
  const std::vector<Vec3> points = {Vec3(0, 0, 2), Vec3(0.2, 0, 2), Vec3(0.1, 0.3, 2)};
  const Vec3 c(0.1, 0.1, 2.0);
  const geometry::Joint drawer = geometry::Joint::prismatic(Vec3(0, 0, -1));
  const auto short_pull = app::axis_segment(drawer, points, {0.0, 0.03});
  REQUIRE(short_pull);
  CHECK((short_pull->from_m - c).norm() < 1e-12);
  CHECK((short_pull->to_m - (c + app::kMinAxisLength_m * Vec3(0, 0, -1))).norm() < 1e-12);
  const auto long_pull = app::axis_segment(drawer, points, {-0.01, 0.3});
  CHECK((long_pull->to_m - (c + 0.31 * Vec3(0, 0, -1))).norm() < 1e-12);

  const geometry::Joint door = geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(-0.3, 0.0, 2.0));
  const auto axis = app::axis_segment(door, points, {0.0, 1.0});
  REQUIRE(axis);
  const Vec3 foot(-0.3, 0.1, 2.0);
  CHECK((0.5 * (axis->from_m + axis->to_m) - foot).norm() < 1e-12);
  // Extent along the axis: 0.2 (the point at y = 0.3) + the margin, each way.
  CHECK((axis->to_m - axis->from_m).norm() == Approx(2 * (0.2 + app::kAxisMargin_m)).margin(1e-12));
  CHECK(std::abs(axis->from_m.x() + 0.3) < 1e-12);
  CHECK(std::abs(axis->to_m.z() - 2.0) < 1e-12);
  CHECK(!app::axis_segment(door, {}, {0.0, 1.0}));
}

TEST_CASE("overlay positions: first, quarters, middle, last, without repeats") {
  CHECK(app::overlay_positions(0).empty());
  CHECK(app::overlay_positions(1) == std::vector<size_t>{0});
  CHECK(app::overlay_positions(3) == std::vector<size_t>{0, 1, 2});
  CHECK(app::overlay_positions(18) == std::vector<size_t>{0, 4, 8, 12, 17});
  CHECK(app::overlay_positions(101) == std::vector<size_t>{0, 25, 50, 75, 100});
}

TEST_CASE("overlay: grey depth base, the tint exactly on the mask, a prismatic arrow from the part's centroid") {
  Frame f;
  f.depth.counts[0] = 1500;  // nearest: brightest
  f.depth.counts[1] = 0;     // no depth: black
  const geometry::Joint joint = geometry::Joint::prismatic(Vec3(1, 0, 0));
  const std::vector<std::optional<std::array<double, 2>>> track = {std::array<double, 2>{5.0, 40.0}, std::nullopt,
                                                                    std::array<double, 2>{15.0, 40.0}};
  app::OverlayInputs in;
  in.camera = &f.camera;
  in.depth = &f.depth;
  in.mask = &f.mask;
  in.joint = &joint;
  in.range = {0.0, 0.4};  // arrow 0.4 m along +x at 2 m: 10 px
  in.hand_track_px = &track;
  in.position = 2;
  const io::ColorImage picture = app::draw_overlay(in);
  REQUIRE(picture.width == kW);
  REQUIRE(picture.height == kH);
  const auto px = [&](int u, int v) {
    const size_t k = 3 * static_cast<size_t>(v * kW + u);
    return std::array<int, 3>{picture.rgb[k], picture.rgb[k + 1], picture.rgb[k + 2]};
  };
  CHECK(px(0, 0) == std::array<int, 3>{app::kGreyNear, app::kGreyNear, app::kGreyNear});
  CHECK(px(1, 0) == std::array<int, 3>{0, 0, 0});
  CHECK(px(63, 0) == std::array<int, 3>{app::kGreyFar, app::kGreyFar, app::kGreyFar});
  const std::array<int, 3> yellow = {app::kAxisLineRgb[0], app::kAxisLineRgb[1], app::kAxisLineRgb[2]};
  const std::array<int, 3> cyan = {app::kTrackRgb[0], app::kTrackRgb[1], app::kTrackRgb[2]};
  // The arrow starts at the projected centroid of the part's points and runs right.
  const std::vector<Vec3> points = app::masked_points(f.camera, 0.001, f.depth, f.mask);
  const artseg::Vec2 start = f.camera.project(*app::centroid(points));
  const int u0 = static_cast<int>(std::lround(start.x()));
  const int v0 = static_cast<int>(std::lround(start.y()));
  CHECK(px(u0, v0) == yellow);
  CHECK(px(u0 + 5, v0) == yellow);
  CHECK(px(u0 - 3, v0) != yellow);  // nothing behind the start
  CHECK(px(7, 40) == cyan);  // the track from (5, 40) to (15, 40), skipping the undetected frame
  CHECK(px(10, 40) == (std::array<int, 3>{app::kHandNowRgb[0], app::kHandNowRgb[1], app::kHandNowRgb[2]}));  // this frame's hand: a circle of radius 5 about (15, 40)
  size_t tinted_off = 0, grey_on = 0, tinted = 0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const auto [r, g, b] = px(u, v);
      const bool on = f.mask.values[static_cast<size_t>(v * kW + u)] != 0;
      const bool is_tinted = r - g >= 127 && b - g >= 127;
      tinted += is_tinted ? 1u : 0u;
      tinted_off += (is_tinted && !on) ? 1u : 0u;
      grey_on += (on && r == g && g == b) ? 1u : 0u;
    }
  }
  CHECK(tinted_off == 0);
  CHECK(grey_on == 0);
  CHECK(tinted > 300);
}

TEST_CASE("PLY writer: size as announced; non-finite vertices and bad edges are refused") {
  io::PlyCloud cloud;
  cloud.vertices.resize(3);
  cloud.edges.push_back({0, 2, 1, 2, 3});
  const std::string bytes = io::format_ply(cloud, "x.ply");
  const size_t header = bytes.find("end_header\n") + 11;
  CHECK(bytes.size() == header + 3 * 15 + 11);
  CHECK_THAT(bytes.substr(0, header), Catch::Matchers::Contains("element vertex 3\n"));
  CHECK_THAT(bytes.substr(0, header), Catch::Matchers::Contains("element edge 1\n"));
  io::PlyCloud bad_edge = cloud;
  bad_edge.edges[0].vertex2 = 3;
  CHECK_THAT(artseg::test::io_error_of([&] { io::format_ply(bad_edge, "x.ply"); }),
             Catch::Matchers::Contains("x.ply: PLY edge 0 names a vertex outside [0, 3)"));
  io::PlyCloud nan_vertex = cloud;
  nan_vertex.vertices[1].y = std::numeric_limits<float>::quiet_NaN();
  CHECK_THAT(artseg::test::io_error_of([&] { io::format_ply(nan_vertex, "x.ply"); }),
             Catch::Matchers::Contains("PLY vertex 1 is not finite"));
  io::PlyCloud bad_comment = cloud;
  bad_comment.comments.push_back("two\nlines");
  CHECK_THAT(artseg::test::io_error_of([&] { io::format_ply(bad_comment, "x.ply"); }),
             Catch::Matchers::Contains("line break"));
}
