#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "segment/axis_band_growth.hpp"
#include "support/cloud_builder.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

enum class Kind { kDoor, kCabinetBeyondHinge, kSideWall, kAboveDoor };

// A door 2 m in front of the camera, hinged on its left edge (x = 0), its
// face flush with the cabinet front that continues beyond the hinge and above
// the door; the cabinet's side wall runs back from the hinge. A 1 cm grid.
// The segmentation found the door only from x >= found_from_m: the strip
// along the hinge moved too little for any frame to see.
struct HingedDoor {
  artseg::test::OwnedCloud reference;
  std::vector<Kind> kind;
  std::vector<uint8_t> flags;
  artseg::align::JointEstimate estimate;

  explicit HingedDoor(double found_from_m, artseg::geometry::JointType type = artseg::geometry::JointType::kRevolute) {
    const Vec3f facing(0, 0, -1);
    const auto add = [&](float x, float y, float z, const Vec3f& n, Kind k) {
      reference.add(Vec3f(x, y, z), n, false);
      kind.push_back(k);
      flags.push_back(k == Kind::kDoor && x >= static_cast<float>(found_from_m) ? 1 : 0);
    };
    const auto cm = [](int i) { return 0.01f * static_cast<float>(i); };
    for (int i = 0; i < 50; ++i) {  // the door: x in [0.005, 0.495]
      for (int j = 0; j < 80; ++j) add(0.005f + cm(i), -0.395f + cm(j), 2.0f, facing, Kind::kDoor);
    }
    for (int i = 0; i < 20; ++i) {  // the cabinet front beyond the hinge
      for (int j = 0; j < 80; ++j) add(-0.005f - cm(i), -0.395f + cm(j), 2.0f, facing, Kind::kCabinetBeyondHinge);
    }
    for (int i = 0; i < 50; ++i) {  // the cabinet front above the door
      for (int j = 1; j <= 10; ++j) add(0.005f + cm(i), -0.395f - cm(j), 2.0f, facing, Kind::kAboveDoor);
    }
    for (int d = 1; d <= 30; ++d) {  // the side wall, going back from the hinge
      for (int j = 0; j < 80; ++j) add(0.0f, -0.395f + cm(j), 2.0f + cm(d), Vec3f(-1, 0, 0), Kind::kSideWall);
    }
    reference.finish(0.01f);
    estimate.joint = type == artseg::geometry::JointType::kRevolute
                         ? artseg::geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(0, 0, 2.0))
                         : artseg::geometry::Joint::prismatic(Vec3(0, 0, -1));
    const double states[] = {0.0, 0.3, 0.6, 0.9, 1.2};
    estimate.frame_count = 5;
    for (size_t k = 0; k < 5; ++k) {
      estimate.states_m_or_rad[k] = type == artseg::geometry::JointType::kRevolute ? states[k] : 0.25 * states[k];
    }
  }

  size_t grow(const AxisBandSettings& settings = AxisBandSettings{}) {
    std::vector<int32_t> cluster_of(reference.positions.size());
    std::vector<uint32_t> queue(reference.positions.size());
    return grow_along_axis(reference.cloud, estimate, ClusterSettings{}, settings,
                           ClusterScratch{Span<int32_t>(cluster_of.data(), cluster_of.size()),
                                          Span<uint32_t>(queue.data(), queue.size())},
                           Span<uint8_t>(flags.data(), flags.size()));
  }
};

}  // namespace

TEST_CASE("axis band: the strip along a door's hinge joins the door; the cabinet does not") {
  HingedDoor door(0.06);
  size_t strip = 0;
  for (size_t k = 0; k < door.kind.size(); ++k) strip += door.kind[k] == Kind::kDoor && door.flags[k] == 0;
  REQUIRE(strip == 6 * 80);
  const size_t added = door.grow();
  CHECK(added == strip);
  for (size_t k = 0; k < door.kind.size(); ++k) {
    INFO("point " << k << " at " << door.reference.positions[k].transpose());
    CHECK((door.flags[k] != 0) == (door.kind[k] == Kind::kDoor));
  }
}

TEST_CASE("axis band: only where no frame moved the point far; off, prismatic or two-sided, nothing") {
  SECTION("points that motion would have shown are not taken, nor what lies past them") {
    // At 1.2 rad a point r from the axis moves 2 r sin(0.6) = 1.13 r: 7.3 cm
    // at r = 6.5 cm, 8.5 cm at r = 7.5 cm (the limit is 8 cm).
    HingedDoor found_from_7(0.07);
    CHECK(found_from_7.grow() == 7 * 80);  // the points at 0.5 .. 6.5 cm
    HingedDoor found_from_8(0.08);
    const std::vector<uint8_t> before = found_from_8.flags;
    CHECK(found_from_8.grow() == 0);  // 7.5 cm is too far, and the strip is reached only through it
    CHECK(found_from_8.flags == before);
  }
  SECTION("off") {
    HingedDoor door(0.06);
    AxisBandSettings off;
    off.enabled = false;
    CHECK(door.grow(off) == 0);
  }
  SECTION("a prismatic joint has no axis band") {
    HingedDoor door(0.06, artseg::geometry::JointType::kPrismatic);
    CHECK(door.grow() == 0);
  }
  SECTION("a part on both sides of its axis (a swivel seat) is not grown") {
    HingedDoor door(0.06);
    for (size_t k = 0; k < door.kind.size(); ++k) {
      if (door.kind[k] == Kind::kCabinetBeyondHinge && door.reference.positions[k].x() < -0.1f) door.flags[k] = 1;
    }
    CHECK(door.grow() == 0);
  }
}
