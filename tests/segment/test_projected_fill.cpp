#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "segment/projected_fill.hpp"
#include "panel_reference.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::Vec3;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A thin door panel 2 m in front of the camera (50 x 50 x 0.4 cm, a 1 cm grid of reference
// points, flagged as the part) before a wall at 3 m (static reference points,
// not flagged), hinged at its left edge about the vertical and swung 70
// degrees, near edge-on. The sensor drops the depth of the whole swung panel
// (grazing), of a 1 px ring around it (a shadow at its silhouette) and of a
// block of the wall far from it; the ray caster's part mask is the truth.
struct EdgeOnDoor {
  artseg::test::MiniScene scene;
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> frame_mm;
  std::vector<uint8_t> part, ring, far_block;
  double state = 70.0 * M_PI / 180.0;

  EdgeOnDoor() {
    scene.camera = artseg::test::mini_camera();
    scene.boxes.push_back({Vec3(0, 0, 3.0), Vec3(3, 3, 0.01), false});         // wall
    scene.boxes.push_back({Vec3(0, 0, 2.002), Vec3(0.25, 0.25, 0.002), true});  // the panel, front face z = 2
    scene.joint = artseg::geometry::Joint::revolute(Vec3(0, 1, 0), Vec3(-0.25, 0, 2.0));
    artseg::test::add_panel_and_wall(reference, flags, 40, 0.03f);
    reference.finish(0.01f);
    scene.render(state, frame_mm, part);
    const int w = scene.camera.width, h = scene.camera.height;
    const auto pixels = static_cast<size_t>(w * h);
    ring.assign(pixels, 0);
    far_block.assign(pixels, 0);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t k = static_cast<size_t>(v * w + u);
        if (part[k] != 0) continue;
        bool next_to_part = false;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int nu = u + du, nv = v + dv;
            if (nu >= 0 && nv >= 0 && nu < w && nv < h && part[static_cast<size_t>(nv * w + nu)] != 0) {
              next_to_part = true;
            }
          }
        }
        ring[k] = next_to_part ? 1 : 0;
        far_block[k] = (u >= 150 && u < 180 && v >= 10 && v < 40) ? 1 : 0;
      }
    }
    for (size_t k = 0; k < pixels; ++k) {
      if (part[k] != 0 || ring[k] != 0 || far_block[k] != 0) frame_mm[k] = 0;
    }
  }

  artseg::cloud::DepthView view() const {
    return artseg::cloud::DepthView{frame_mm.data(), scene.camera.width, scene.camera.height,
                                    static_cast<size_t>(scene.camera.width), 0.001};
  }
  size_t fill(std::vector<uint8_t>& mask, const artseg::cloud::MaskView& person = artseg::cloud::MaskView{},
              const ProjectedFillSettings& settings = ProjectedFillSettings{}) const {
    return fill_unmeasured_part(scene.camera, view(), person, artseg::cloud::LabelSettings{}, reference.cloud,
                                Span<const uint8_t>(flags.data(), flags.size()),
                                artseg::geometry::joint_motion(scene.joint, state), settings,
                                Span<uint8_t>(mask.data(), mask.size()));
  }
};

// The rim rule alone, without the splats' kept core (rim_keep_radius_factor
// 0): the tests of the rim and of the person mask drive it so.
ProjectedFillSettings rim_only() {
  ProjectedFillSettings settings;
  settings.rim_keep_radius_factor = 0.0;
  return settings;
}

}  // namespace

TEST_CASE("projected fill: the edge-on panel's pixels without depth are taken, the wall's are not") {
  const EdgeOnDoor d;
  size_t part_pixels = 0, ring_pixels = 0, block_pixels = 0;
  for (size_t k = 0; k < d.part.size(); ++k) {
    part_pixels += d.part[k] != 0 ? 1u : 0u;
    ring_pixels += d.ring[k];
    block_pixels += d.far_block[k];
  }
  REQUIRE(part_pixels > 150);  // 70 degrees off the image plane: a narrow strip
  REQUIRE(ring_pixels > 100);
  REQUIRE(block_pixels == 900);
  std::vector<uint8_t> mask(d.part.size(), 0);
  const size_t added = d.fill(mask, artseg::cloud::MaskView{}, rim_only());
  size_t part_taken = 0, ring_taken = 0, other_taken = 0;
  for (size_t k = 0; k < mask.size(); ++k) {
    CHECK((mask[k] == 0 || mask[k] == 255));
    if (mask[k] == 0) continue;
    CHECK(d.frame_mm[k] == 0);  // only pixels without depth
    if (d.part[k] != 0) {
      ++part_taken;
    } else if (d.ring[k] != 0) {
      ++ring_taken;
    } else {
      ++other_taken;  // the far block, or anything else: the wall points are not the part
    }
  }
  CHECK(added == part_taken + ring_taken + other_taken);
  // The panel's own rim (covered pixels next to the wall) is dropped too: a
  // narrow strip loses its outermost pixels where they border the ring's
  // outer side; the rest is taken.
  CHECK(part_taken >= part_pixels * 90 / 100);
  CHECK(other_taken == 0);
  // Splats reach a voxel past the outermost part points; the rim rule drops
  // covered pixels next to the wall seen past the panel: the shadow ring
  // around the silhouette is not taken, but for a ring pixel whose four
  // neighbours are all covered or without depth (measured: 2 of 140).
  CHECK(ring_taken * 50 <= ring_pixels);
}

TEST_CASE("projected fill: under the person mask only pixels with no occluder beside them are taken") {
  EdgeOnDoor d;
  const auto pixels = d.part.size();
  const int w = d.scene.camera.width, h = d.scene.camera.height;
  // The person mask covers the panel's upper half. In its upper rows (v < 50)
  // the hand stands in front of the panel, measured at 1.5 m on every second
  // column of the panel's pixels (a hand's pixels the sensor did measure),
  // the others unmeasured as before.
  std::vector<uint8_t> person(pixels, 0);
  for (size_t k = 0; k < pixels; ++k) {
    const int u = static_cast<int>(k) % w, v = static_cast<int>(k) / w;
    person[k] = v < 72 ? 255 : 0;
    if (v < 50 && d.part[k] != 0 && u % 2 == 0) d.frame_mm[k] = 1500;
  }
  const artseg::cloud::MaskView person_view{person.data(), w, h, static_cast<size_t>(w)};
  const auto occluder_within_1px = [&](size_t k) {
    const int u = static_cast<int>(k) % w, v = static_cast<int>(k) / w;
    for (int nv = std::max(v - 1, 0); nv <= std::min(v + 1, h - 1); ++nv) {
      for (int nu = std::max(u - 1, 0); nu <= std::min(u + 1, w - 1); ++nu) {
        if (d.frame_mm[static_cast<size_t>(nv * w + nu)] == 1500) return true;
      }
    }
    return false;
  };
  std::vector<uint8_t> mask(pixels, 0);
  d.fill(mask, person_view, rim_only());
  size_t hand_side = 0, free_part = 0, free_taken = 0, lower_part = 0, lower_taken = 0;
  for (size_t k = 0; k < pixels; ++k) {
    if (d.frame_mm[k] != 0) {
      CHECK(mask[k] == 0);  // measured: left to part_mask()
    } else if (person[k] != 0 && occluder_within_1px(k)) {
      ++hand_side;
      CHECK(mask[k] == 0);  // the hand is in front here
    } else if (person[k] != 0 && d.part[k] != 0) {
      ++free_part;
      free_taken += mask[k] != 0 ? 1u : 0u;
    } else if (d.part[k] != 0) {
      ++lower_part;
      lower_taken += mask[k] != 0 ? 1u : 0u;
    }
  }
  CHECK(hand_side > 30);
  CHECK(free_part > 30);
  CHECK(lower_part > 50);
  CHECK(free_taken >= free_part * 90 / 100);
  CHECK(lower_taken >= lower_part * 90 / 100);
  // A second fill adds nothing: every pixel it could take is taken.
  CHECK(d.fill(mask, person_view, rim_only()) == 0);

  // person_occluder_px = -1: nothing under the person mask is taken.
  ProjectedFillSettings never = rim_only();
  never.person_occluder_px = -1;
  std::vector<uint8_t> strict(pixels, 0);
  d.fill(strict, person_view, never);
  size_t strict_lower = 0;
  for (size_t k = 0; k < pixels; ++k) {
    if (person[k] != 0) CHECK(strict[k] == 0);
    if (person[k] == 0 && strict[k] != 0) ++strict_lower;
  }
  // Below the person mask the strict rule takes no more: its untaken pixels
  // without depth make a rim for the lower half's first row (312 of 324 here).
  CHECK(strict_lower <= lower_taken);
  CHECK(strict_lower * 10 >= lower_taken * 9);
}

TEST_CASE("projected fill: a covered pixel within half a voxel of a part point is never the rim") {
  const EdgeOnDoor d;
  const int w = d.scene.camera.width;
  // The pixels within the kept core of a part point's splat (the settings'
  // rim_keep_radius_factor of a voxel around its projection).
  const ProjectedFillSettings settings;
  REQUIRE(settings.rim_keep_radius_factor > 0.0);
  const artseg::geometry::RigidMotion T_frame_ref = artseg::geometry::joint_motion(d.scene.joint, d.state);
  std::vector<uint8_t> core(d.part.size(), 0);
  const artseg::cloud::FrameCloud& reference = d.reference.cloud;
  for (size_t k = 0; k < reference.count; ++k) {
    if (d.flags[k] == 0) continue;
    const Vec3 p = T_frame_ref.rotation * reference.positions_m[k].cast<double>() + T_frame_ref.translation;
    const Eigen::Vector2d centre = d.scene.camera.project(p);
    const double radius_px = settings.rim_keep_radius_factor * d.scene.camera.fx * reference.voxel_m / p.z();
    for (size_t pixel = 0; pixel < core.size(); ++pixel) {
      const double du = static_cast<double>(static_cast<int>(pixel) % w) - centre.x();
      const double dv = static_cast<double>(static_cast<int>(pixel) / w) - centre.y();
      if (du * du + dv * dv <= radius_px * radius_px) core[pixel] = 1;
    }
  }
  std::vector<uint8_t> rim_rule(d.part.size(), 0), kept(d.part.size(), 0);
  d.fill(rim_rule, artseg::cloud::MaskView{}, rim_only());
  d.fill(kept, artseg::cloud::MaskView{}, settings);
  size_t part_rim_rule = 0, part_kept = 0, ring_kept = 0, ring_pixels = 0;
  for (size_t k = 0; k < kept.size(); ++k) {
    CHECK((kept[k] == 0 || kept[k] == 255));
    // It only keeps: what the rim rule takes, it takes too; what it adds lies
    // in a splat's core.
    if (rim_rule[k] != 0) CHECK(kept[k] != 0);
    if (kept[k] != 0 && rim_rule[k] == 0) CHECK(core[k] != 0);
    if (d.part[k] != 0) {
      part_rim_rule += rim_rule[k] != 0 ? 1u : 0u;
      part_kept += kept[k] != 0 ? 1u : 0u;
    }
    ring_pixels += d.ring[k];
    if (d.ring[k] != 0 && kept[k] != 0) ++ring_kept;
  }
  // Some of the strip's outermost pixels the rim rule dropped are kept
  // (measured: 634 -> 637 of the panel's pixels); of the shadow ring only
  // pixels within half a voxel of the panel's edge points (the reference's
  // outermost points lie on the edge here, not half a voxel inside), 16 of 140.
  CAPTURE(part_rim_rule, part_kept, ring_kept, ring_pixels);
  CHECK(part_kept > part_rim_rule);
  CHECK(ring_kept * 5 <= ring_pixels);
}

TEST_CASE("projected fill: off, the mask is unchanged") {
  const EdgeOnDoor d;
  std::vector<uint8_t> mask(d.part.size(), 0);
  ProjectedFillSettings off;
  off.enabled = false;
  CHECK(d.fill(mask, artseg::cloud::MaskView{}, off) == 0);
  for (uint8_t m : mask) CHECK(m == 0);
}

namespace {

// The panel face-on (state 0) with its depth measured, except in a hole of
// 12 x 12 px in its middle and a band of 6 px straddling its right edge (3 px
// on the panel, 3 px on the wall 1 m behind it).
struct HoledPanel {
  EdgeOnDoor d;
  std::vector<uint8_t> hole, band;

  HoledPanel() {
    d.state = 0.0;
    d.scene.render(0.0, d.frame_mm, d.part);
    const int w = d.scene.camera.width, h = d.scene.camera.height;
    const auto pixels = static_cast<size_t>(w * h);
    hole.assign(pixels, 0);
    band.assign(pixels, 0);
    int right_edge = 0;  // the panel's last column on the image's middle row
    for (int u = 0; u < w; ++u) {
      if (d.part[static_cast<size_t>((h / 2) * w + u)] != 0) right_edge = u;
    }
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t k = static_cast<size_t>(v * w + u);
        hole[k] = (std::abs(u - w / 2) < 6 && std::abs(v - h / 2) < 6) ? 1 : 0;
        band[k] = (u > right_edge - 3 && u <= right_edge + 3 && std::abs(v - h / 2) < 20) ? 1 : 0;
        if (hole[k] != 0 || band[k] != 0) d.frame_mm[k] = 0;
      }
    }
  }
};

}  // namespace

TEST_CASE("projected fill: a hole in the panel's depth is taken whole, the room past its edge is not") {
  const HoledPanel p;
  // The measured part pixels are on the mask already (as from part_mask()).
  std::vector<uint8_t> mask(p.d.part.size(), 0);
  for (size_t k = 0; k < mask.size(); ++k) mask[k] = (p.d.part[k] != 0 && p.d.frame_mm[k] != 0) ? 255 : 0;
  p.d.fill(mask);
  size_t hole_pixels = 0, hole_taken = 0, band_part = 0, band_part_taken = 0, band_wall_taken = 0;
  for (size_t k = 0; k < mask.size(); ++k) {
    if (p.hole[k] != 0) {
      ++hole_pixels;
      hole_taken += mask[k] != 0 ? 1u : 0u;
    }
    if (p.band[k] != 0 && p.d.part[k] != 0) {
      ++band_part;
      band_part_taken += mask[k] != 0 ? 1u : 0u;
    }
    if (p.band[k] != 0 && p.d.part[k] == 0) band_wall_taken += mask[k] != 0 ? 1u : 0u;
  }
  REQUIRE(hole_pixels == 121);
  REQUIRE(band_part == 3 * 39);
  // Inside the panel no covered pixel borders one that sees past it.
  CHECK(hole_taken == hole_pixels);
  // At the edge, the covered pixels next to the wall (or to an uncovered
  // pixel without depth) are the rim: the wall's pixels are never taken, the
  // panel's outermost column of the band may be lost.
  CHECK(band_wall_taken == 0);
  CHECK(band_part_taken >= 2 * 39);
}

TEST_CASE("projected fill: a depth beyond the labels' range is no measurement, as the labels read it") {
  // The swung panel's dropped pixels read 9 m instead of 0 (beyond
  // LabelSettings::max_depth_m): pass 1 must take them exactly as it takes 0.
  EdgeOnDoor d;
  std::vector<uint8_t> with_zero(d.part.size(), 0);
  const size_t added_zero = d.fill(with_zero);
  REQUIRE(added_zero > 100);
  for (size_t k = 0; k < d.part.size(); ++k) {
    if (d.frame_mm[k] == 0 && d.part[k] != 0) d.frame_mm[k] = 9000;
  }
  REQUIRE(9.0 > artseg::cloud::LabelSettings{}.max_depth_m);
  std::vector<uint8_t> with_far(d.part.size(), 0);
  const size_t added_far = d.fill(with_far);
  CHECK(added_far == added_zero);
  CHECK(with_far == with_zero);
}

TEST_CASE("the fill's marks settle as the byte-by-byte rule, at every length and offset, every byte value") {
  // The oracle: each byte on its own.
  const auto settle_one = [](uint8_t m, size_t& added) -> uint8_t {
    if (m == detail::kFillPredicted || m == detail::kFillCore) {
      ++added;
      return 255;
    }
    return m == detail::kFillDropped ? uint8_t{0} : m;
  };
  std::vector<uint8_t> values(300);
  for (size_t k = 0; k < values.size(); ++k) values[k] = static_cast<uint8_t>((k * 37 + k / 7) % 256);
  for (size_t k = 0; k < values.size(); k += 5) values[k] = detail::kFillPredicted;  // runs of marks too
  for (size_t k = 100; k < 140; ++k) values[k] = detail::kFillCore;
  for (size_t k = 200; k < 216; ++k) values[k] = 0;  // a block with nothing marked
  for (size_t offset = 0; offset < 17; ++offset) {
    for (size_t length = 0; length + offset <= values.size(); length += 7) {
      std::vector<uint8_t> fast(values), expected(values);
      size_t expected_added = 0;
      for (size_t k = offset; k < offset + length; ++k) expected[k] = settle_one(expected[k], expected_added);
      const size_t added = detail::settle_fill_marks(Span<uint8_t>(fast.data() + offset, length));
      REQUIRE(added == expected_added);
      REQUIRE(fast == expected);  // and nothing outside the span touched
    }
  }
  // Every byte value in every lane position.
  for (int value = 0; value < 256; ++value) {
    std::vector<uint8_t> fast(33, static_cast<uint8_t>(value)), expected(fast);
    size_t expected_added = 0;
    for (uint8_t& m : expected) m = settle_one(m, expected_added);
    CHECK(detail::settle_fill_marks(Span<uint8_t>(fast.data(), fast.size())) == expected_added);
    CHECK(fast == expected);
  }
}
