// build_frame_cloud (one gathering scan, trials over the gathered pixels,
// depth table) against the obvious reference (every attempt a full rescan
// with depth_or_zero_m and legacy normals): bit-identical clouds on
// constructed images that force coarsening and truncation, with and without
// the region of interest, with holes and out-of-range depth, row padding.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "cloud/depth_table.hpp"
#include "cloud/frame_cloud.hpp"
#include "cloud/normals.hpp"
#include "reference_frame_cloud.hpp"
#include "support/random.hpp"
#include "support/test_camera.hpp"

using artseg::Arena;
using artseg::Span;
using namespace artseg::cloud;

namespace {

constexpr int kW = 96;
constexpr int kH = 72;
constexpr size_t kStride = kW + 7;  // padded rows
constexpr double kUnitM = 0.001;

// A slanted wall with boxes (moved in the frame), noise, holes (0), counts
// nearer than the range (100 = 0.1 m) and beyond it (60000 = 60 m), and
// garbage in the row padding.
struct Images {
  std::vector<uint16_t> frame = std::vector<uint16_t>(kStride * kH, 0);
  std::vector<uint16_t> background = std::vector<uint16_t>(kStride * kH, 0);
  std::vector<uint8_t> person = std::vector<uint8_t>(kStride * kH, 0);
  explicit Images(uint64_t seed) {
    std::mt19937_64 rng(seed);
    artseg::test::Normal noise(0.0, 3.0);
    artseg::test::UniformInt<int> any(0, 999);
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        const size_t k = static_cast<size_t>(v) * kStride + static_cast<size_t>(u);
        const double wall = 1800.0 + 6.0 * u + 2.0 * v;
        double bg = wall;
        double fr = wall;
        if (u >= 20 && u < 45 && v >= 15 && v < 40) bg = wall - 250.0;  // a box in the background
        if (u >= 24 && u < 49 && v >= 17 && v < 42) fr = wall - 250.0;  // ... moved in the frame
        if (u >= 60 && u < 80 && v >= 40 && v < 65) fr = wall - 600.0 + 9.0 * (u - 60);  // a new, tilted part
        background[k] = static_cast<uint16_t>(bg + noise(rng));
        frame[k] = static_cast<uint16_t>(fr + noise(rng));
        const int r = any(rng);
        if (r < 30) frame[k] = 0;
        else if (r < 40) frame[k] = 100;
        else if (r < 50) frame[k] = 60000;
        if (any(rng) < 20) background[k] = 0;
        if (u >= 5 && u < 14 && v >= 30 && v < 60) person[k] = 1;
      }
      for (size_t u = kW; u < kStride; ++u) {
        frame[static_cast<size_t>(v) * kStride + u] = 777;
        background[static_cast<size_t>(v) * kStride + u] = 777;
        person[static_cast<size_t>(v) * kStride + u] = 1;
      }
    }
  }
  DepthView frame_view() const { return DepthView{frame.data(), kW, kH, kStride, kUnitM}; }
  DepthView background_view() const { return DepthView{background.data(), kW, kH, kStride, kUnitM}; }
  MaskView person_view() const { return MaskView{person.data(), kW, kH, kStride}; }
};

// The normal rule written out plainly (every neighbour bounds-checked and
// indexed on its own): the oracle of normal_at's offset-addressed template.
bool plain_normal(const DepthView& depth, const RayTable& rays, const LabelSettings& range, int u, int v, float z_m,
                  const NormalSettings& settings, Vec3f& normal_out) {
  const float max_change_m = static_cast<float>(settings.max_depth_change_factor) * z_m;
  const auto point = [&](int x, int y, float z) {
    return rays.point(static_cast<size_t>(y) * static_cast<size_t>(depth.width) + static_cast<size_t>(x), z);
  };
  const auto neighbour = [&](int x, int y, Vec3f& out) {
    if (!depth.contains(x, y)) return false;
    const float z = depth_or_zero_m(depth.at(x, y), depth.unit_m, range);
    if (z <= 0.0f || std::abs(z - z_m) > max_change_m) return false;
    out = point(x, y, z);
    return true;
  };
  const Vec3f centre = point(u, v, z_m);
  const auto difference = [&](int du, int dv, Vec3f& out) {
    Vec3f plus = Vec3f::Zero();
    Vec3f minus = Vec3f::Zero();
    const bool has_plus = neighbour(u + du, v + dv, plus);
    const bool has_minus = neighbour(u - du, v - dv, minus);
    if (!has_plus && !has_minus) return false;
    out = has_plus ? (has_minus ? Vec3f(plus - minus) : Vec3f(plus - centre)) : Vec3f(centre - minus);
    return true;
  };
  for (int half = settings.half_window_px; half >= 1; half /= 2) {
    Vec3f du_vec = Vec3f::Zero();
    Vec3f dv_vec = Vec3f::Zero();
    if (difference(half, 0, du_vec) && difference(0, half, dv_vec)) {
      Vec3f n = du_vec.cross(dv_vec);
      const float length = n.norm();
      if (length > 0.0f && std::isfinite(length)) {
        n /= length;
        normal_out = n.dot(centre) > 0.0f ? Vec3f(-n) : n;
        return true;
      }
    }
  }
  return false;
}

struct Tables {
  std::vector<Vec2f> ray_storage = std::vector<Vec2f>(static_cast<size_t>(kW * kH));
  std::vector<float> depth_storage = std::vector<float>(DepthTable::kEntries);
  RayTable rays;
  DepthTable depth;
  explicit Tables(const LabelSettings& range) {
    rays.build(artseg::test::centred_camera(kW, kH, 80.0), Span<Vec2f>(ray_storage.data(), ray_storage.size()));
    depth.build(kUnitM, range, Span<float>(depth_storage.data(), depth_storage.size()));
  }
};

template <typename T>
bool same_bits(const T* a, const T* b, size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(T)) == 0;
}

// A cloud and its voxel scratch reserved in one arena that a measuring pass
// sized exactly (the estimator's way: measure, then place).
struct ArenaCloud {
  std::vector<unsigned char> memory;
  FrameCloud cloud;
  VoxelScratch scratch;
  bool exhausted = false;
  ArenaCloud(size_t capacity, size_t pixels) {
    Arena measure;
    cloud.reserve(measure, capacity);
    scratch.reserve(measure, capacity, pixels);
    memory.resize(measure.high_water());
    Arena arena(memory.data(), memory.size());
    cloud.reserve(arena, capacity);
    scratch.reserve(arena, capacity, pixels);
    exhausted = arena.exhausted();
  }
};

struct Coverage {
  int dynamic_coarsened = 0;
  int static_coarsened = 0;
  int truncated = 0;
  int whole = 0;
};

void compare_with_reference(const FrameCloud& cloud, const DepthView& depth, const std::vector<PixelLabel>& labels,
                            const Tables& tables, const Vec3f* roi, const CloudSettings& settings, size_t capacity,
                            Coverage& coverage);

// Builds the cloud both ways and requires every field bit-identical.
void check_against_reference(const DepthView& depth, const std::vector<PixelLabel>& labels, const Tables& tables,
                             const Vec3f* roi, const CloudSettings& settings, size_t capacity, Coverage& coverage) {
  const size_t pixels = static_cast<size_t>(kW * kH);
  ArenaCloud placed(capacity, pixels);
  REQUIRE_FALSE(placed.exhausted);
  FrameCloud& cloud = placed.cloud;
  VoxelScratch& scratch = placed.scratch;
  // Stale scratch from an earlier, different build must not leak in.
  build_frame_cloud(depth, Span<const PixelLabel>(labels.data(), labels.size()), tables.rays, tables.depth, nullptr,
                    CloudSettings{}, scratch, cloud);
  build_frame_cloud(depth, Span<const PixelLabel>(labels.data(), labels.size()), tables.rays, tables.depth, roi,
                    settings, scratch, cloud);
  compare_with_reference(cloud, depth, labels, tables, roi, settings, capacity, coverage);
}

// Requires cloud (built with these inputs) bit-identical to the reference.
void compare_with_reference(const FrameCloud& cloud, const DepthView& depth, const std::vector<PixelLabel>& labels,
                            const Tables& tables, const Vec3f* roi, const CloudSettings& settings, size_t capacity,
                            Coverage& coverage) {
  const artseg::test::ReferenceCloud expected =
      artseg::test::reference_frame_cloud(depth, labels, tables.rays, roi, settings, capacity);
  REQUIRE(cloud.count == expected.positions_m.size());
  CHECK(cloud.dynamic_count == expected.dynamic_count);
  CHECK(cloud.truncated == expected.truncated);
  CHECK(same_bits(&cloud.voxel_m, &expected.voxel_m, 1));
  CHECK(same_bits(&cloud.dynamic_voxel_m, &expected.dynamic_voxel_m, 1));
  CHECK(same_bits(cloud.positions_m.data(), expected.positions_m.data(), cloud.count));
  CHECK(same_bits(cloud.normals.data(), expected.normals.data(), cloud.count));
  CHECK(same_bits(cloud.pixels.data(), expected.pixels.data(), cloud.count));
  CHECK(same_bits(cloud.labels.data(), expected.labels.data(), cloud.count));
  // The tree over the same points: the same order.
  std::vector<uint32_t> order(cloud.count);
  std::vector<KdNode> nodes(KdTree::node_capacity(cloud.count));
  KdTree tree;
  tree.build(expected.positions_m.data(), cloud.count, Span<uint32_t>(order.data(), order.size()),
             Span<KdNode>(nodes.data(), nodes.size()));
  CHECK(cloud.tree.size() == cloud.count);
  CHECK(same_bits(cloud.tree_order.data(), order.data(), cloud.count));
  if (cloud.dynamic_voxel_m > settings.voxel_m) ++coverage.dynamic_coarsened;
  if (cloud.voxel_m > settings.voxel_m) ++coverage.static_coarsened;
  if (cloud.truncated) ++coverage.truncated; else ++coverage.whole;
}

}  // namespace

TEST_CASE("build_frame_cloud is bit-identical to the full-rescan reference") {
  LabelSettings range;
  const Tables tables(range);
  Coverage coverage;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Images images(seed);
    std::vector<PixelLabel> labels(static_cast<size_t>(kW * kH));
    std::vector<uint8_t> scratch(labels.size());
    label_pixels(images.frame_view(), images.background_view(), images.person_view(), tables.depth, range,
                 Span<uint8_t>(scratch.data(), scratch.size()), Span<PixelLabel>(labels.data(), labels.size()));
    // Random labels too: any mix the cloud may be given.
    std::vector<PixelLabel> random_labels(labels.size());
    std::mt19937_64 rng(seed + 100);
    artseg::test::UniformInt<int> label_of(0, 3);
    for (PixelLabel& l : random_labels) l = static_cast<PixelLabel>(label_of(rng));
    const Vec3f hand = tables.rays.point(static_cast<size_t>(50 * kW + 68), 1.6f);
    for (const std::vector<PixelLabel>* labelling : {&labels, &random_labels}) {
      for (const size_t capacity : {size_t{20000}, size_t{600}, size_t{160}, size_t{40}, size_t{7}, size_t{1}}) {
        for (const float voxel_m : {0.01f, 0.025f}) {
          for (const int max_coarsening : {0, 4}) {
            for (const bool with_roi : {false, true}) {
              CloudSettings settings;
              settings.voxel_m = voxel_m;
              settings.max_coarsening = max_coarsening;
              settings.roi_radius_m = 0.4f;
              INFO("seed " << seed << " capacity " << capacity << " voxel " << voxel_m << " coarsening "
                           << max_coarsening << " roi " << with_roi);
              check_against_reference(images.frame_view(), *labelling, tables, with_roi ? &hand : nullptr, settings,
                                      capacity, coverage);
            }
          }
        }
      }
    }
  }
  // The cases reach every branch of the coarsening.
  CHECK(coverage.dynamic_coarsened > 0);
  CHECK(coverage.static_coarsened > 0);
  CHECK(coverage.truncated > 0);
  CHECK(coverage.whole > 0);
}

TEST_CASE("build_frame_cloud: scratch too small for the image gives an empty, truncated cloud") {
  LabelSettings range;
  const Tables tables(range);
  const Images images(7);
  std::vector<PixelLabel> labels(static_cast<size_t>(kW * kH), PixelLabel::kStatic);
  ArenaCloud placed(100, 10);
  FrameCloud& cloud = placed.cloud;
  VoxelScratch& scratch = placed.scratch;
  build_frame_cloud(images.frame_view(), Span<const PixelLabel>(labels.data(), labels.size()), tables.rays,
                    tables.depth, nullptr, CloudSettings{}, scratch, cloud);
  CHECK(cloud.count == 0);
  CHECK(cloud.truncated);
  CHECK(cloud.tree.size() == 0);
}

TEST_CASE("one scratch over builds that fit at other coarsening steps gives the reference's clouds") {
  // The scratch remembers the step where the last build fitted and tries
  // that edge first: builds whose edge grows and shrinks from one to the next
  // (voxels and regions in a shuffled order) check that the guess never
  // changes a cloud.
  LabelSettings range;
  const Tables tables(range);
  const size_t pixels = static_cast<size_t>(kW * kH);
  const Vec3f hand = tables.rays.point(static_cast<size_t>(50 * kW + 68), 1.6f);
  Coverage coverage;
  int step_changes = 0;
  for (const size_t capacity : {size_t{600}, size_t{160}, size_t{40}}) {
    ArenaCloud placed(capacity, pixels);
    REQUIRE_FALSE(placed.exhausted);
    FrameCloud& cloud = placed.cloud;
    VoxelScratch& scratch = placed.scratch;
    struct Build {
      uint64_t seed;
      float voxel_m;
      bool with_roi;
    };
    std::vector<Build> builds;
    for (uint64_t seed = 4; seed <= 5; ++seed) {
      for (const float voxel_m : {0.004f, 0.01f, 0.02f, 0.04f, 0.08f}) {
        for (const bool with_roi : {false, true}) builds.push_back({seed, voxel_m, with_roi});
      }
    }
    std::shuffle(builds.begin(), builds.end(), std::mt19937_64(capacity));
    for (int round = 0; round < 2; ++round) {
      for (const Build& b : builds) {
        const Images images(b.seed);
        std::vector<PixelLabel> labels(pixels);
        std::vector<uint8_t> label_scratch(pixels);
        label_pixels(images.frame_view(), images.background_view(), images.person_view(), tables.depth, range,
                     Span<uint8_t>(label_scratch.data(), pixels), Span<PixelLabel>(labels.data(), pixels));
        CloudSettings settings;
        settings.voxel_m = b.voxel_m;
        settings.roi_radius_m = 0.4f;
        const Vec3f* roi = b.with_roi ? &hand : nullptr;
        const int steps_before[2] = {scratch.fitted_step[0], scratch.fitted_step[1]};
        INFO("capacity " << capacity << " seed " << b.seed << " voxel " << b.voxel_m << " roi " << b.with_roi);
        build_frame_cloud(images.frame_view(), Span<const PixelLabel>(labels.data(), pixels), tables.rays,
                          tables.depth, roi, settings, scratch, cloud);
        compare_with_reference(cloud, images.frame_view(), labels, tables, roi, settings, capacity, coverage);
        if (scratch.fitted_step[0] != steps_before[0] || scratch.fitted_step[1] != steps_before[1]) ++step_changes;
      }
    }
  }
  CHECK(coverage.dynamic_coarsened > 0);
  CHECK(coverage.static_coarsened > 0);
  CHECK(coverage.truncated > 0);
  CHECK(coverage.whole > 0);
  CHECK(step_changes > 10);  // the guess was often wrong, both ways
}

TEST_CASE("the depth table, table labels and table normals equal the direct conversions") {
  LabelSettings range;
  const Tables tables(range);
  for (uint32_t count = 0; count < DepthTable::kEntries; ++count) {
    const float direct = depth_or_zero_m(static_cast<uint16_t>(count), kUnitM, range);
    const float table = tables.depth.metres(static_cast<uint16_t>(count));
    REQUIRE(same_bits(&direct, &table, 1));
  }
  for (uint64_t seed = 11; seed <= 13; ++seed) {
    const Images images(seed);
    const size_t pixels = static_cast<size_t>(kW * kH);
    std::vector<PixelLabel> direct(pixels), fast(pixels);
    std::vector<uint8_t> scratch(pixels);
    for (const bool with_person : {false, true}) {
      const MaskView person = with_person ? images.person_view() : MaskView{};
      label_pixels(images.frame_view(), images.background_view(), person, range,
                   Span<uint8_t>(scratch.data(), pixels), Span<PixelLabel>(direct.data(), pixels));
      label_pixels(images.frame_view(), images.background_view(), person, tables.depth, range,
                   Span<uint8_t>(scratch.data(), pixels), Span<PixelLabel>(fast.data(), pixels));
      CHECK(direct == fast);
      size_t dynamic = 0, statics = 0;
      for (const PixelLabel l : fast) {
        dynamic += l == PixelLabel::kDynamic ? 1u : 0u;
        statics += l == PixelLabel::kStatic ? 1u : 0u;
      }
      CHECK(dynamic > 100);  // the image has both kinds (the comparison means something)
      CHECK(statics > 100);
    }
    size_t normals = 0;
    for (int v = 0; v < kH; ++v) {
      for (int u = 0; u < kW; ++u) {
        const DepthView view = images.frame_view();
        const float z = depth_or_zero_m(view.at(u, v), kUnitM, range);
        if (z <= 0.0f) continue;
        Vec3f a = Vec3f::Zero(), b = Vec3f::Zero();
        const bool has_a = normal_at(view, tables.rays, range, u, v, z, NormalSettings{}, a);
        const bool has_b = normal_at(view, tables.depth, tables.rays, u, v, z, NormalSettings{}, b);
        REQUIRE(has_a == has_b);
        CHECK(same_bits(a.data(), b.data(), 3));
        Vec3f c = Vec3f::Zero();
        REQUIRE(plain_normal(view, tables.rays, range, u, v, z, NormalSettings{}, c) == has_a);
        CHECK(same_bits(a.data(), c.data(), 3));
        normals += has_a ? 1u : 0u;
      }
    }
    CHECK(normals > pixels / 2);
  }
}

TEST_CASE("voxel_key equals the std::floor form on every kind of coordinate") {
  const auto reference = [](const Vec3f& p, float inverse_voxel, uint64_t tag) {
    const auto cell = [inverse_voxel](float x) {
      const float scaled = std::floor(x * inverse_voxel);
      if (!(std::abs(scaled) < 1099511627776.0f)) return int64_t{0};
      const auto i = static_cast<int64_t>(scaled) + (int64_t{1} << 19);
      return i & ((int64_t{1} << 20) - 1);
    };
    return (static_cast<int64_t>(tag & 1u) << 60) | (cell(p.x()) << 40) | (cell(p.y()) << 20) | cell(p.z());
  };
  std::vector<float> values{0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, -1e-30f, 1e-30f, 8388607.5f, -8388607.5f,
                            8388608.0f, -8388609.0f, 1099511627776.0f, -1099511627776.0f, 1099511562240.0f,
                            -1099511562240.0f, 3e38f, -3e38f, std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                            // around 2^24 (every float whole) and 2^31 (the end of the 32-bit fast path)
                            16777216.0f, -16777218.0f, 16777215.5f, -16777215.5f, 2147483520.0f, -2147483520.0f,
                            2147483648.0f, -2147483648.0f, 2147483904.0f, -2147483904.0f, 4294967296.0f};
  std::mt19937_64 rng(5);
  artseg::test::Uniform<float> metres(-6.0f, 6.0f);
  for (int k = 0; k < 20000; ++k) values.push_back(metres(rng));
  for (int k = 0; k < 2000; ++k) values.push_back(static_cast<float>(static_cast<int>(rng() % 2001) - 1000) * 0.015f);
  size_t checked = 0;
  for (const float inverse_voxel : {1.0f, 1.0f / 0.015f, 1.0f / 0.0225f, 1.0f / 0.05f, 1000.0f}) {
    for (size_t k = 0; k + 2 < values.size(); ++k) {
      const Vec3f p(values[k], values[k + 1], values[k + 2]);
      REQUIRE(voxel_key(p, inverse_voxel, k & 1u) == reference(p, inverse_voxel, k & 1u));
      ++checked;
    }
  }
  CHECK(checked > 100000);
}
