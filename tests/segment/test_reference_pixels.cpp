#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "cloud/ray_table.hpp"
#include "segment/reference_pixels.hpp"
#include "support/cloud_builder.hpp"
#include "support/mini_scene.hpp"

using artseg::Span;
using artseg::cloud::Vec3f;
using namespace artseg::segment;

namespace {

// A wall 2 m in front of the camera (1 px = 1.18 cm) with a drawer front set
// flush in it, a 41 x 29 cm rectangle whose outline falls on pixel boundaries.
// The reference voxels (3 cm apart) put the part's outermost centres 3 mm
// inside the outline, the static ones 2.7 cm outside it: the voxels' outline
// is 1.2 cm out, the nearest voxel's flag takes a ring of wall pixels. In the
// one used frame the drawer is pushed 10 cm in (pulled toward the camera it
// would hide a ring of the wall, which the frame then says nothing about); the
// rim of its opening shows the cavity's back, 30 cm behind the wall.
struct FlushDrawer {
  artseg::geometry::PinholeCamera camera = artseg::test::mini_camera();
  const float half_x_m = 17.5f * 2.0f / 170.0f, half_y_m = 12.5f * 2.0f / 170.0f;
  const float pull_m = 0.1f;
  artseg::test::OwnedCloud reference;
  std::vector<uint8_t> flags;
  std::vector<uint16_t> background_mm, frame_mm;
  std::vector<artseg::cloud::Vec2f> ray_storage;
  artseg::cloud::RayTable rays;
  artseg::align::JointEstimate joint;

  FlushDrawer() {
    const auto centres = [](float half_m, int low, int high) {
      std::vector<float> out{0.0f};  // mirrored about the centre: 0 closes the gap there
      for (int k = low; k <= high; ++k) {
        out.push_back(half_m - 0.003f + 0.03f * static_cast<float>(k));
        out.push_back(-(half_m - 0.003f + 0.03f * static_cast<float>(k)));
      }
      return out;
    };
    for (float x : centres(half_x_m, -6, 13)) {
      for (float y : centres(half_y_m, -4, 12)) {
        reference.add(Vec3f(x, y, 2.0f), Vec3f(0, 0, -1), false);
        flags.push_back(on_drawer(x, y) ? 1 : 0);
      }
    }
    reference.finish(0.03f);
    const auto pixels = static_cast<size_t>(camera.width * camera.height);
    background_mm.assign(pixels, 2000);
    frame_mm.assign(pixels, 2000);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const auto xn = static_cast<float>((u - camera.cx) / camera.fx);
        const auto yn = static_cast<float>((v - camera.cy) / camera.fy);
        if (on_drawer(xn * 2.1f, yn * 2.1f)) {
          frame_mm[index(u, v)] = 2100;
        } else if (on_drawer(xn * 2.0f, yn * 2.0f)) {
          frame_mm[index(u, v)] = 2300;
        }
      }
    }
    ray_storage.resize(artseg::cloud::RayTable::entries(camera));
    rays.build(camera, Span<artseg::cloud::Vec2f>(ray_storage.data(), ray_storage.size()));
    joint.joint = artseg::geometry::Joint::prismatic(artseg::Vec3(0, 0, 1));
    joint.states_m_or_rad[1] = static_cast<double>(pull_m);
    joint.frame_count = 2;
  }
  bool on_drawer(float x, float y) const { return std::abs(x) < half_x_m && std::abs(y) < half_y_m; }
  size_t index(int u, int v) const { return static_cast<size_t>(v * camera.width + u); }
  artseg::cloud::DepthView view(const std::vector<uint16_t>& mm) const {
    return artseg::cloud::DepthView{mm.data(), camera.width, camera.height, static_cast<size_t>(camera.width), 0.001};
  }
  // The reference's pixel mask (a bit a pixel); with_frames false: no evidence, the voxels alone.
  std::vector<uint8_t> pixel_mask(bool with_frames, const PartMaskSettings& settings = PartMaskSettings{},
                                  size_t* count = nullptr, std::vector<uint8_t>* judged = nullptr) const {
    std::vector<uint8_t> out(part_bit_bytes(background_mm.size())), judged_bits(out.size());
    const std::array<FrameImage, 2> images{FrameImage{view(background_mm), {}}, FrameImage{view(frame_mm), {}}};
    const Visibility visibility{with_frames ? &camera : nullptr, Span<const FrameImage>(images.data(), 2)};
    const Span<const uint8_t> part(flags.data(), flags.size());
    const size_t n = reference_part_pixels(view(background_mm), rays, artseg::cloud::LabelSettings{},
                                           reference.cloud, part, part_bounds(reference.cloud, part, 0.03f), 0.03f,
                                           settings, joint, visibility, 0.01, Span<uint8_t>(out.data(), out.size()),
                                           Span<uint8_t>(judged_bits.data(), judged_bits.size()));
    if (count != nullptr) *count = n;
    if (judged != nullptr) *judged = judged_bits;
    return out;
  }
  // Pixels whose mask disagrees with the drawer's true outline.
  size_t wrong(const std::vector<uint8_t>& mask) const {
    size_t count = 0;
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const float x = static_cast<float>((u - camera.cx) / camera.fx) * 2.0f;
        const float y = static_cast<float>((v - camera.cy) / camera.fy) * 2.0f;
        if (part_bit(Span<const uint8_t>(mask.data(), mask.size()), index(u, v)) != on_drawer(x, y)) ++count;
      }
    }
    return count;
  }
};

}  // namespace

TEST_CASE("reference pixels: the frames' evidence puts the part's outline on the pixel, the voxels miss a ring") {
  const FlushDrawer scene;
  const std::vector<uint8_t> voxels = scene.pixel_mask(false);
  const std::vector<uint8_t> pixels = scene.pixel_mask(true);
  // The voxels' outline lies 1.2 cm (1 px) out: a ring of wall pixels, 35 + 25 px a side pair.
  CHECK(scene.wrong(voxels) >= 2 * (35 + 25));
  CHECK(scene.wrong(pixels) == 0);
}

TEST_CASE("reference pixels: a point is judged by the reference pixel that saw it, where the depths agree") {
  const FlushDrawer scene;
  std::vector<uint8_t> judged;
  const std::vector<uint8_t> mask = scene.pixel_mask(true, PartMaskSettings{}, nullptr, &judged);
  const ReferencePixels seen{&scene.camera, scene.view(scene.background_mm),
                             Span<const uint8_t>(mask.data(), mask.size()),
                             Span<const uint8_t>(judged.data(), judged.size())};
  const artseg::cloud::LabelSettings range;
  // Just inside and just outside the outline, on the wall.
  CHECK(reference_verdict(seen, range, Vec3f(scene.half_x_m - 0.005f, 0.0f, 2.0f)) == PixelVerdict::kPart);
  CHECK(reference_verdict(seen, range, Vec3f(scene.half_x_m + 0.005f, 0.0f, 2.0f)) == PixelVerdict::kOther);
  // On the wall 20 cm beside the drawer, outside the part's box: never
  // judged, so unknown (not off), though the wall's voxels are there.
  CHECK(reference_verdict(seen, range, Vec3f(scene.half_x_m + 0.2f, 0.0f, 2.0f)) == PixelVerdict::kUnknown);
  // 10 cm in front of the wall: the reference saw another surface there.
  CHECK(reference_verdict(seen, range, Vec3f(0.0f, 0.0f, 1.9f)) == PixelVerdict::kUnknown);
  // Without the reference's pixels nothing is known.
  CHECK(reference_verdict(ReferencePixels{}, range, Vec3f(0.0f, 0.0f, 2.0f)) == PixelVerdict::kUnknown);
}

TEST_CASE("reference pixels: off, none are judged; a frame that moves a point too little says nothing") {
  const FlushDrawer scene;
  PartMaskSettings off;
  off.reference_pixels = false;
  size_t count = 1;
  std::vector<uint8_t> judged;
  const std::vector<uint8_t> none = scene.pixel_mask(true, off, &count, &judged);
  CHECK(count == 0);
  for (uint8_t byte : none) CHECK(byte == 0);
  for (uint8_t byte : judged) CHECK(byte == 0);
  // The drawer moves 10 cm; the agreement at 2 m is about a centimetre: with
  // the move required to exceed 100 agreements the frame is no evidence, and
  // the voxels decide alone.
  PartMaskSettings far;
  far.min_move_agreements = 100.0;
  CHECK(scene.pixel_mask(true, far) == scene.pixel_mask(false));
  CHECK(scene.pixel_mask(true) != scene.pixel_mask(false));
}

TEST_CASE("part_bit: a pixel beyond the mask's bits is not set") {
  const std::vector<uint8_t> bits{0xff, 0x01};
  const Span<const uint8_t> mask(bits.data(), bits.size());
  CHECK(part_bit(mask, 7));
  CHECK(part_bit(mask, 8));
  CHECK_FALSE(part_bit(mask, 9));
  CHECK_FALSE(part_bit(mask, 16));
  CHECK_FALSE(part_bit(mask, 1000));
  CHECK_FALSE(part_bit(Span<const uint8_t>{}, 0));
}
