#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "cloud/labels.hpp"
#include "cloud/ray_table.hpp"
#include "cloud/depth_table.hpp"
#include "segment/part_mask.hpp"
#include "segment/reference_pixels.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::cloud::PixelLabel;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A door face 2 m in front of the camera (1 px = 1.2 cm), segmented in the
// reference, seen unmoved in the frame. The hand stands 2.5 cm in front of it
// over a 9 x 9 px square; the person mask covers that square grown by 6 px (a
// segmenter's mask is grown; the labels grow it by 4 px more).
struct DoorBehindHand {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> background_mm, frame_mm;
  std::vector<uint8_t> person;
  std::vector<PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;
  const int hand_u = 96, hand_v = 72;

  DoorBehindHand() {
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        reference.add(Vec3f(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), 2.0f), Vec3f(0, 0, -1), false);
        flags.push_back(1);
      }
    }
    reference.finish(0.01f);
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    background_mm.assign(pixels, 2000);
    frame_mm.assign(pixels, 2000);
    person.assign(pixels, 0);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const int du = std::abs(u - hand_u), dv = std::abs(v - hand_v);
        const size_t k = index(u, v);
        if (du <= 4 && dv <= 4) frame_mm[k] = 1975;
        if (du <= 10 && dv <= 10) person[k] = 255;
      }
    }
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view(frame_mm), view(background_mm),
                                artseg::cloud::MaskView{person.data(), camera.width, camera.height,
                                                        static_cast<size_t>(camera.width)},
                                artseg::cloud::LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
  }
  size_t index(int u, int v) const { return static_cast<size_t>(v * camera.width + u); }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), camera.width, camera.height, static_cast<size_t>(camera.width), 0.001};
  }
  std::vector<uint8_t> mask() const {
    std::vector<uint8_t> out(labels.size());
    const Span<const uint8_t> part(flags.data(), flags.size());
    part_mask(view(frame_mm), Span<const PixelLabel>(labels.data(), labels.size()), rays,
              artseg::cloud::LabelSettings{}, reference.cloud, part, part_bounds(reference.cloud, part, 0.03f),
              artseg::geometry::RigidMotion{}, 0.03f, PartMaskSettings{}, Span<uint8_t>(out.data(), out.size()));
    return out;
  }
};

}  // namespace

TEST_CASE("part mask: the part seen under the grown person mask is the part; the hand in front is not") {
  const DoorBehindHand scene;
  const std::vector<uint8_t> mask = scene.mask();
  size_t under_person = 0;
  for (int v = scene.hand_v - 14; v <= scene.hand_v + 14; ++v) {
    for (int u = scene.hand_u - 14; u <= scene.hand_u + 14; ++u) {
      const size_t k = scene.index(u, v);
      const int du = std::abs(u - scene.hand_u), dv = std::abs(v - scene.hand_v);
      INFO("pixel " << u << ", " << v);
      if (du <= 4 && dv <= 4) {
        CHECK(mask[k] == 0);  // the hand: within tau of the door, off its surface
      } else {
        CHECK(mask[k] == 255);  // the door, wherever the person mask lies over it
        if (scene.labels[k] == PixelLabel::kPerson) ++under_person;
      }
    }
  }
  CHECK(under_person == 29 * 29 - 9 * 9);  // the hand grown by 6 + 4 px on each side
}

namespace {

// A door face (x < 0) and the cabinet face beside it (x > 0), one plane 2 m in
// front of the camera, sampled every cm; the segmentation left every 5th
// door point of every 5th row out (holes a voxel wide, as on the catalog's
// sliding door). The frame sees the door slid by slide_m along x (in its
// plane, so every pixel is static); the pixels the door left show the
// cabinet. The oracle: a pixel is the door when its point, moved back, is
// on the door, more than a vote radius plus a pixel from the door's edge.
struct HoledDoor {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> depth_mm;
  std::vector<PixelLabel> labels;
  std::vector<artseg::cloud::Vec2f> ray_storage, bound_storage;
  artseg::cloud::RayTable rays;
  artseg::cloud::RayTable bounded_rays;  // with row and column bounds, as the estimator's

  HoledDoor() {
    for (int i = -40; i <= 40; ++i) {
      for (int j = -20; j <= 20; ++j) {
        reference.add(Vec3f(0.01f * static_cast<float>(i), 0.01f * static_cast<float>(j), 2.0f), Vec3f(0, 0, -1), false);
        const bool hole = (i + 40) % 5 == 2 && (j + 20) % 5 == 2;
        flags.push_back(i < 0 && !hole ? 1 : 0);
      }
    }
    reference.finish(0.01f);
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    depth_mm.assign(pixels, 2000);
    const artseg::cloud::DepthView view{depth_mm.data(), camera.width, camera.height,
                                        static_cast<size_t>(camera.width), 0.001};
    labels.resize(pixels);
    std::vector<uint8_t> scratch(pixels);
    artseg::cloud::label_pixels(view, view, artseg::cloud::MaskView{}, artseg::cloud::LabelSettings{},
                                Span<uint8_t>(scratch.data(), scratch.size()),
                                Span<PixelLabel>(labels.data(), labels.size()));
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
    bound_storage.resize(artseg::cloud::RayTable::bound_entries(camera));
    bounded_rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()),
                       Span<artseg::cloud::Vec2f>(bound_storage.data(), bound_storage.size()));
  }
  std::vector<uint8_t> mask(float slide_m, const PartMaskSettings& settings) const {
    std::vector<uint8_t> out(labels.size());
    const Span<const uint8_t> part(flags.data(), flags.size());
    artseg::geometry::RigidMotion T_ref_frame;
    T_ref_frame.translation = artseg::Vec3(-static_cast<double>(slide_m), 0.0, 0.0);
    part_mask(artseg::cloud::DepthView{depth_mm.data(), camera.width, camera.height,
                                       static_cast<size_t>(camera.width), 0.001},
              Span<const PixelLabel>(labels.data(), labels.size()), rays, artseg::cloud::LabelSettings{},
              reference.cloud, part, part_bounds(reference.cloud, part, 0.03f), T_ref_frame, 0.03f, settings,
              Span<uint8_t>(out.data(), out.size()));
    return out;
  }
  // Counts the oracle's door pixels and those of them on the mask, and the
  // mask's pixels the oracle puts off the door.
  struct Tally {
    size_t door = 0, door_on_mask = 0, off_door_on_mask = 0;
  };
  Tally tally(const std::vector<uint8_t>& mask, float slide_m) const {
    Tally t;
    const double margin_m = 0.02 + 2.0 / camera.fx;  // vote radius + a pixel at 2 m
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const double x_m = (u - camera.cx) / camera.fx * 2.0, y_m = (v - camera.cy) / camera.fy * 2.0;
        const double x_ref_m = x_m - slide_m;
        if (std::abs(y_m) > 0.15 || x_ref_m < -0.35 || x_ref_m > 0.35) continue;
        const bool on_mask = mask[static_cast<size_t>(v * camera.width + u)] == 255;
        if (x_ref_m < -margin_m && x_m < -margin_m) {
          ++t.door;
          if (on_mask) ++t.door_on_mask;
        } else if (x_ref_m > margin_m || x_m > margin_m) {
          if (on_mask) ++t.off_door_on_mask;
        }
      }
    }
    return t;
  }
};

}  // namespace

TEST_CASE("part mask: voxel-wide holes in the segmented part are voted over; the coplanar cabinet stays out") {
  const HoledDoor scene;
  PartMaskSettings no_vote;
  no_vote.vote_radius_factor = 0.0;
  for (const float slide_m : {0.0f, -0.06f}) {
    INFO("slide " << slide_m << " m");
    const HoledDoor::Tally voted = scene.tally(scene.mask(slide_m, PartMaskSettings{}), slide_m);
    const HoledDoor::Tally nearest = scene.tally(scene.mask(slide_m, no_vote), slide_m);
    REQUIRE(voted.door > 500);
    CHECK(voted.door_on_mask == voted.door);
    CHECK(voted.off_door_on_mask == 0);
    CHECK(nearest.off_door_on_mask == 0);
    // The nearest point's flag alone loses the pixels over the holes (about
    // one in 25 of the door's points).
    CHECK(nearest.door_on_mask < voted.door - voted.door / 50);
  }
}

namespace {

// HoledDoor's mask in both forms (the depth counts converted directly and by
// the estimator's table), with the reference's per-pixel mask `pixels`.
struct BothForms {
  std::vector<uint8_t> direct, table;
};
BothForms both_forms(const HoledDoor& scene, float slide_m, const PartMaskSettings& settings,
                     const ReferencePixels* pixels, float box_margin_m = 0.03f) {
  BothForms out;
  out.direct.assign(scene.labels.size(), 7);
  out.table.assign(scene.labels.size(), 7);
  const Span<const uint8_t> part(scene.flags.data(), scene.flags.size());
  artseg::geometry::RigidMotion T_ref_frame;
  T_ref_frame.translation = artseg::Vec3(-static_cast<double>(slide_m), 0.0, 0.0);
  const artseg::cloud::DepthView view{scene.depth_mm.data(), scene.camera.width, scene.camera.height,
                                      static_cast<size_t>(scene.camera.width), 0.001};
  const artseg::cloud::LabelSettings range;
  std::vector<float> storage(artseg::cloud::DepthTable::kEntries);
  artseg::cloud::DepthTable table;
  table.build(0.001, range, Span<float>(storage.data(), storage.size()));
  const Box3f box = part_bounds(scene.reference.cloud, part, box_margin_m);
  const Span<const PixelLabel> labels(scene.labels.data(), scene.labels.size());
  const size_t n_direct = part_mask(view, labels, scene.rays, range, scene.reference.cloud, part, box, T_ref_frame,
                                    0.03f, settings, Span<uint8_t>(out.direct.data(), out.direct.size()), pixels);
  const size_t n_table = part_mask(view, table, labels, scene.rays, range, scene.reference.cloud, part, box,
                                   T_ref_frame, 0.03f, settings, Span<uint8_t>(out.table.data(), out.table.size()),
                                   pixels);
  CHECK(n_direct == n_table);
  // Over only the rows and columns of the box's window (the estimator's
  // form): the same mask.
  std::vector<uint8_t> windowed(scene.labels.size(), 7);
  const size_t n_windowed = part_mask(view, table, labels, scene.bounded_rays, range, scene.reference.cloud, part,
                                      box, T_ref_frame, 0.03f, settings,
                                      Span<uint8_t>(windowed.data(), windowed.size()), pixels);
  CHECK(n_windowed == n_table);
  CHECK(windowed == out.table);
  size_t on = 0;
  for (uint8_t m : out.direct) on += m == 255 ? 1u : 0u;
  CHECK(on == n_direct);
  return out;
}

// A per-pixel reference mask over HoledDoor's plane: part where part_at(x_m)
// holds, judged where judged_at(x_m) does (x_m: the pixel's point's x at 2 m).
template <typename PartAt, typename JudgedAt>
void reference_bits(const HoledDoor& scene, PartAt part_at, JudgedAt judged_at, std::vector<uint8_t>& part,
                    std::vector<uint8_t>& judged) {
  part.assign(part_bit_bytes(scene.depth_mm.size()), 0);
  judged.assign(part.size(), 0);
  for (int v = 0; v < scene.camera.height; ++v) {
    for (int u = 0; u < scene.camera.width; ++u) {
      const size_t k = static_cast<size_t>(v * scene.camera.width + u);
      const double x_m = (u - scene.camera.cx) / scene.camera.fx * 2.0;
      if (part_at(x_m)) part[k / 8] = static_cast<uint8_t>(part[k / 8] | (1u << (k % 8)));
      if (judged_at(x_m)) judged[k / 8] = static_cast<uint8_t>(judged[k / 8] | (1u << (k % 8)));
    }
  }
}

size_t on_count(const std::vector<uint8_t>& mask) {
  size_t n = 0;
  for (uint8_t m : mask) n += m == 255 ? 1u : 0u;
  return n;
}

}  // namespace

TEST_CASE("part mask: the table form is the direct form, bit for bit, with and without reference pixels") {
  const HoledDoor scene;
  std::vector<uint8_t> part, judged;
  reference_bits(
      scene, [](double x_m) { return x_m < 0.0 || (x_m > 0.05 && x_m < 0.1); },
      [](double x_m) { return x_m < 0.15; }, part, judged);
  const artseg::cloud::DepthView reference_view{scene.depth_mm.data(), scene.camera.width, scene.camera.height,
                                                static_cast<size_t>(scene.camera.width), 0.001};
  const ReferencePixels pixels{&scene.camera, reference_view, Span<const uint8_t>(part.data(), part.size()),
                               Span<const uint8_t>(judged.data(), judged.size())};
  for (const float slide_m : {0.0f, -0.06f, -0.065f}) {
    INFO("slide " << slide_m << " m");
    const BothForms none = both_forms(scene, slide_m, PartMaskSettings{}, nullptr);
    CHECK(none.direct == none.table);
    const BothForms seen = both_forms(scene, slide_m, PartMaskSettings{}, &pixels);
    CHECK(seen.direct == seen.table);
  }
}

TEST_CASE("part mask: a reference pixel judged part adds; one judged off or not judged leaves it to the voxels") {
  const HoledDoor scene;
  const artseg::cloud::DepthView reference_view{scene.depth_mm.data(), scene.camera.width, scene.camera.height,
                                                static_cast<size_t>(scene.camera.width), 0.001};
  // The cabinet's strip 5-10 cm right of the door's edge judged part (the
  // voxels put it off), the rest judged off; the part's box grown to take it in.
  std::vector<uint8_t> part, judged;
  reference_bits(
      scene, [](double x_m) { return x_m > 0.05 && x_m < 0.1; }, [](double) { return true; }, part, judged);
  const ReferencePixels on_strip{&scene.camera, reference_view, Span<const uint8_t>(part.data(), part.size()),
                              Span<const uint8_t>(judged.data(), judged.size())};
  const float box_m = 0.12f;
  const std::vector<uint8_t> voxels = both_forms(scene, 0.0f, PartMaskSettings{}, nullptr, box_m).direct;
  const std::vector<uint8_t> with_strip = both_forms(scene, 0.0f, PartMaskSettings{}, &on_strip, box_m).direct;
  PartMaskSettings off;
  off.reference_pixels = false;
  CHECK(both_forms(scene, 0.0f, off, &on_strip, box_m).direct == voxels);  // off: the voxels alone
  size_t strip = 0, strip_on = 0, strip_on_voxels = 0, elsewhere_differs = 0;
  for (int v = 0; v < scene.camera.height; ++v) {
    for (int u = 0; u < scene.camera.width; ++u) {
      const size_t k = static_cast<size_t>(v * scene.camera.width + u);
      const double x_m = (u - scene.camera.cx) / scene.camera.fx * 2.0;
      const double y_m = (v - scene.camera.cy) / scene.camera.fy * 2.0;
      if (std::abs(y_m) > 0.15) continue;
      if (x_m > 0.06 && x_m < 0.09) {
        ++strip;
        strip_on += with_strip[k] == 255 ? 1u : 0u;
        strip_on_voxels += voxels[k] == 255 ? 1u : 0u;
      } else if (!(x_m > 0.04 && x_m < 0.11)) {
        elsewhere_differs += with_strip[k] != voxels[k] ? 1u : 0u;
      }
    }
  }
  REQUIRE(strip >= 40);
  CHECK(strip_on == strip);     // judged part: taken
  CHECK(strip_on_voxels == 0);  // the voxels: the cabinet
  CHECK(elsewhere_differs == 0);  // judged off on the door: the voxels still take it

  // Slid 6.5 cm: a static pixel on the door whose own point is nearer the
  // reference than its moved-back point is dropped where its reference pixel
  // is judged off, and left to the voxels (the door: kept) where it was
  // never judged.
  std::vector<uint8_t> no_part, all_judged, none_judged;
  reference_bits(
      scene, [](double) { return false; }, [](double) { return true; }, no_part, all_judged);
  reference_bits(
      scene, [](double) { return false; }, [](double) { return false; }, no_part, none_judged);
  const ReferencePixels judged_off{&scene.camera, reference_view, Span<const uint8_t>(no_part.data(), no_part.size()),
                                   Span<const uint8_t>(all_judged.data(), all_judged.size())};
  const ReferencePixels unjudged{&scene.camera, reference_view, Span<const uint8_t>(no_part.data(), no_part.size()),
                                 Span<const uint8_t>(none_judged.data(), none_judged.size())};
  const std::vector<uint8_t> slid_voxels = both_forms(scene, -0.065f, PartMaskSettings{}, nullptr).direct;
  const std::vector<uint8_t> slid_off = both_forms(scene, -0.065f, PartMaskSettings{}, &judged_off).direct;
  const std::vector<uint8_t> slid_unjudged = both_forms(scene, -0.065f, PartMaskSettings{}, &unjudged).direct;
  CHECK(slid_unjudged == slid_voxels);
  CHECK(on_count(slid_off) < on_count(slid_voxels));
  for (size_t k = 0; k < slid_off.size(); ++k) {
    if (slid_off[k] == 255) CHECK(slid_voxels[k] == 255);  // judged off only removes
  }
}
