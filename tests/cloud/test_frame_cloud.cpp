#include <catch2/catch.hpp>

#include <vector>

#include "cloud/frame_cloud.hpp"
#include "support/test_camera.hpp"

using artseg::Arena;
using artseg::Span;
using namespace artseg::cloud;

namespace {

constexpr int kW = 160;
constexpr int kH = 120;

artseg::geometry::PinholeCamera camera() { return artseg::test::centred_camera(kW, kH, 140.0); }

// A fronto-parallel wall at 2 m with a 10 cm-closer box in the middle
// (the box pixels dynamic against the plain wall background).
struct Fixture {
  std::vector<uint16_t> depth = std::vector<uint16_t>(kW * kH, 2000);
  std::vector<uint16_t> background = std::vector<uint16_t>(kW * kH, 2000);
  std::vector<PixelLabel> labels = std::vector<PixelLabel>(kW * kH);
  std::vector<uint8_t> scratch = std::vector<uint8_t>(kW * kH);
  std::vector<Vec2f> ray_storage = std::vector<Vec2f>(kW * kH);
  std::vector<float> depth_storage = std::vector<float>(DepthTable::kEntries);
  RayTable rays;
  DepthTable depth_table;
  std::vector<unsigned char> memory;
  FrameCloud cloud;
  VoxelScratch voxels;
  explicit Fixture(size_t capacity) {
    for (int v = 50; v < 70; ++v)
      for (int u = 70; u < 90; ++u) depth[static_cast<size_t>(v * kW + u)] = 1900;
    rays.build(camera(), Span<Vec2f>(ray_storage.data(), ray_storage.size()));
    depth_table.build(0.001, LabelSettings{}, Span<float>(depth_storage.data(), depth_storage.size()));
    label_pixels(view(), DepthView{background.data(), kW, kH, kW, 0.001}, MaskView{},
                 LabelSettings{}, Span<uint8_t>(scratch.data(), scratch.size()),
                 Span<PixelLabel>(labels.data(), labels.size()));
    Arena measure;
    cloud.reserve(measure, capacity);
    voxels.reserve(measure, capacity, kW * kH);
    memory.resize(measure.used());
    Arena arena(memory.data(), memory.size());
    cloud.reserve(arena, capacity);
    voxels.reserve(arena, capacity, kW * kH);
    REQUIRE_FALSE(arena.exhausted());
  }
  DepthView view() const { return DepthView{depth.data(), kW, kH, kW, 0.001}; }
  void build(const Vec3f* roi, const CloudSettings& settings) {
    build_frame_cloud(view(), Span<const PixelLabel>(labels.data(), labels.size()), rays, depth_table, roi,
                      settings, voxels, cloud);
  }
};

}  // namespace

TEST_CASE("frame cloud: voxel centroids on the surfaces, normals, labels, tree") {
  Fixture f(20000);
  CloudSettings settings;
  settings.voxel_m = 0.02f;
  f.build(nullptr, settings);
  REQUIRE(f.cloud.count > 0);
  CHECK_FALSE(f.cloud.truncated);
  CHECK(f.cloud.voxel_m == 0.02f);
  // The wall spans 2.29 m x 1.71 m at 2 m: about (2.29 / 0.02) * (1.71 / 0.02) voxels.
  const double wall_voxels = (160.0 / 140.0 * 2.0 / 0.02) * (120.0 / 140.0 * 2.0 / 0.02);
  CHECK(static_cast<double>(f.cloud.count) == Approx(wall_voxels).epsilon(0.15));
  size_t dynamic = 0;
  for (size_t k = 0; k < f.cloud.count; ++k) {
    const Vec3f& p = f.cloud.positions_m[k];
    const bool on_box = std::abs(p.z() - 1.9f) < 1e-3f;
    CHECK((on_box || std::abs(p.z() - 2.0f) < 1e-3f));
    CHECK((f.cloud.labels[k] == PixelLabel::kDynamic) == on_box);
    dynamic += on_box ? 1u : 0u;
    // Normals face the camera (away from the box's edges they are -z).
    if (f.cloud.normals[k].norm() > 0.5f) CHECK(f.cloud.normals[k].z() < 0.0f);
  }
  CHECK(dynamic == f.cloud.dynamic_count);
  CHECK(dynamic > 0);
  // The tree finds each stored point.
  for (size_t k = 0; k < f.cloud.count; k += 97) {
    CHECK(f.cloud.tree.nearest(f.cloud.positions_m[k], 1e-3f).index == static_cast<int32_t>(k));
  }
}

TEST_CASE("frame cloud: the region of interest keeps only points near the hand") {
  Fixture f(20000);
  const Vec3f hand(0.0f, 0.0f, 1.9f);
  CloudSettings settings;
  settings.roi_radius_m = 0.3f;
  f.build(&hand, settings);
  REQUIRE(f.cloud.count > 0);
  for (size_t k = 0; k < f.cloud.count; ++k) {
    // A voxel centroid of points within the radius lies within it.
    CHECK((f.cloud.positions_m[k] - hand).norm() <= 0.3f + 1e-4f);
  }
}

TEST_CASE("frame cloud: capacity forces coarser voxels, then truncation; deterministic") {
  Fixture f(2000);
  CloudSettings settings;
  settings.voxel_m = 0.01f;
  f.build(nullptr, settings);
  CHECK(f.cloud.count <= 2000);
  CHECK(f.cloud.voxel_m > 0.01f);
  CHECK_FALSE(f.cloud.truncated);
  const std::vector<Vec3f> first(f.cloud.positions_m.begin(), f.cloud.positions_m.begin() + static_cast<std::ptrdiff_t>(f.cloud.count));
  f.build(nullptr, settings);
  const std::vector<Vec3f> second(f.cloud.positions_m.begin(), f.cloud.positions_m.begin() + static_cast<std::ptrdiff_t>(f.cloud.count));
  CHECK(first == second);

  Fixture tiny(10);
  tiny.build(nullptr, settings);
  CHECK(tiny.cloud.truncated);
  CHECK(tiny.cloud.count == 10);
}
