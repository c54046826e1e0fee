// grow_connected (segment/connected_growth.hpp) skips blocks of pixels that
// no part pixel is near; the oracle is the plain sweep it replaced (every
// pixel tried, in sweep order), kept here verbatim. On random depth images,
// masks and verdicts the two give the same mask and count, bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "segment/connected_growth.hpp"
#include "support/random.hpp"

using artseg::Span;
using artseg::cloud::DepthView;
using artseg::cloud::LabelSettings;

namespace {

namespace oracle {
using namespace artseg;
using namespace artseg::segment;
// The sweep before the block skip (session 14), unchanged.
template <typename Qualifies>
size_t oracle_grow(const cloud::DepthView& depth, const cloud::LabelSettings& range, double continuity_factor,
                      int max_sweeps, Span<uint8_t> mask, const Qualifies& qualifies) {
  // Mask values while growing: kChecked marks a pixel found not to qualify (it
  // is cleared to 0 at the end), so each pixel is judged at most once.
  constexpr uint8_t kPart = 255;
  constexpr uint8_t kChecked = 1;
  const auto width = static_cast<size_t>(depth.width);
  const auto continuity = static_cast<float>(continuity_factor);
  const auto depth_at = [&](int u, int v) { return cloud::depth_or_zero_m(depth.at(u, v), depth.unit_m, range); };
  // Takes (u, v) when it is continuous with a part neighbour and qualifies.
  const auto try_take = [&](int u, int v, int nu, int nv) {
    const size_t pixel = static_cast<size_t>(v) * width + static_cast<size_t>(u);
    if (mask[pixel] != 0 || !depth.contains(nu, nv)) return false;
    const size_t neighbour = static_cast<size_t>(nv) * width + static_cast<size_t>(nu);
    if (mask[neighbour] != kPart) return false;
    const float z = depth_at(u, v);
    const float z_neighbour = depth_at(nu, nv);
    if (z <= 0.0f || z_neighbour <= 0.0f || std::abs(z - z_neighbour) > continuity * z) return false;
    mask[pixel] = qualifies(pixel, z) ? kPart : kChecked;
    return mask[pixel] == kPart;
  };

  // The rows holding part pixels. A forward sweep takes a pixel only next to
  // a part pixel on its left or above, so it starts at the first such row and
  // ends past the last one once a row stays without part pixels; the backward
  // sweep likewise upward. The rows it skips could take nothing.
  int first_row = depth.height, last_row = -1;
  for (int v = 0; v < depth.height; ++v) {
    for (size_t k = static_cast<size_t>(v) * width; k < static_cast<size_t>(v + 1) * width; ++k) {
      if (mask[k] == kPart) {
        first_row = std::min(first_row, v);
        last_row = v;
        break;
      }
    }
  }
  size_t added = 0;
  for (int sweep = 0; sweep < max_sweeps && last_row >= 0; ++sweep) {
    size_t added_now = 0;
    const bool forward = sweep % 2 == 0;
    const int step = forward ? 1 : -1;
    int new_first = depth.height, new_last = -1;
    bool previous_has_part = false;
    for (int v = forward ? first_row : last_row; v >= 0 && v < depth.height; v += step) {
      const bool inside = v >= first_row && v <= last_row;
      if (!inside && !previous_has_part) break;
      bool has_part = false;
      for (int i = 0; i < depth.width; ++i) {
        const int u = forward ? i : depth.width - 1 - i;
        if (try_take(u, v, u - step, v) || try_take(u, v, u, v - step)) ++added_now;
        has_part = has_part || mask[static_cast<size_t>(v) * width + static_cast<size_t>(u)] == kPart;
      }
      if (has_part) {
        new_first = std::min(new_first, v);
        new_last = std::max(new_last, v);
      }
      previous_has_part = has_part;
    }
    first_row = std::min(first_row, new_first);
    last_row = std::max(last_row, new_last);
    added += added_now;
    if (added_now == 0 && sweep > 0) break;
  }
  for (size_t k = 0; k < width * static_cast<size_t>(depth.height); ++k) {
    if (mask[k] == kChecked) mask[k] = 0;
  }
  return added;
}

}  // namespace oracle

double uni(std::mt19937_64& rng, double lo, double hi) { return artseg::test::random_uniform(rng, lo, hi); }
int below(std::mt19937_64& rng, int n) { return static_cast<int>(uni(rng, 0.0, n)) % n; }

}  // namespace

TEST_CASE("connected growth: the block skip gives the plain sweep's mask, bit for bit") {
  std::mt19937_64 rng(20261225);
  const LabelSettings range;
  size_t grown_total = 0, trials = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int width = trial % 5 == 0 ? 1 + below(rng, 20) : 8 + below(rng, 120);
    const int height = 1 + below(rng, 60);
    // Depth: a few planes side by side (continuous within, jumps between),
    // noise and holes (0), in millimetres.
    std::vector<uint16_t> depth_mm(static_cast<size_t>(width) * static_cast<size_t>(height));
    const double base = uni(rng, 600.0, 3000.0);
    const double slope_u = uni(rng, -3.0, 3.0), slope_v = uni(rng, -3.0, 3.0);
    const int split = below(rng, width + 1);
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        double z = base + slope_u * u + slope_v * v + (u >= split ? 400.0 : 0.0) + uni(rng, -1.0, 1.0);
        if (uni(rng, 0.0, 1.0) < 0.03) z = 0.0;
        depth_mm[static_cast<size_t>(v * width + u)] = static_cast<uint16_t>(std::max(0.0, z));
      }
    }
    const DepthView depth{depth_mm.data(), width, height, static_cast<size_t>(width), 0.001};
    // Seeds: a few random rectangles of part pixels.
    std::vector<uint8_t> mask(depth_mm.size(), 0);
    const int seeds = below(rng, 4);
    for (int s = 0; s < seeds; ++s) {
      const int u0 = below(rng, width), v0 = below(rng, height);
      const int u1 = std::min(width, u0 + 1 + below(rng, 6)), v1 = std::min(height, v0 + 1 + below(rng, 6));
      for (int v = v0; v < v1; ++v) std::fill(mask.begin() + (v * width + u0), mask.begin() + (v * width + u1), uint8_t{255});
    }
    // Now and then stray values (neither part nor free: 1, as a pixel found
    // not to qualify, and 7), which neither sweep takes or grows from.
    if (trial % 3 == 0) {
      for (uint8_t& m : mask) {
        const double r = uni(rng, 0.0, 1.0);
        if (m == 0 && r < 0.02) m = 1;
        if (m == 0 && r > 0.98) m = 7;
      }
    }
    // A verdict that depends on the pixel alone: most qualify, some do not.
    const uint64_t salt = static_cast<uint64_t>(below(rng, 1 << 20));
    const double keep = uni(rng, 0.5, 1.0);
    const auto qualifies = [&](size_t pixel, float) {
      const uint64_t h = artseg::util::splitmix64(pixel ^ salt);
      return static_cast<double>(h >> 11) * 0x1.0p-53 < keep;
    };
    const double continuity = uni(rng, 0.002, 0.02);
    const int sweeps = 1 + below(rng, 8);
    std::vector<uint8_t> expected = mask;
    const size_t expected_added =
        oracle::oracle_grow(depth, range, continuity, sweeps, Span<uint8_t>(expected.data(), expected.size()), qualifies);
    const size_t added = artseg::segment::grow_connected(depth, range, continuity, sweeps,
                                                         Span<uint8_t>(mask.data(), mask.size()), qualifies);
    INFO("trial " << trial << ", " << width << " x " << height << ", " << sweeps << " sweeps");
    REQUIRE(added == expected_added);
    REQUIRE(mask == expected);
    grown_total += added;
    if (added > 0) ++trials;
  }
  CHECK(trials >= 150);        // most trials grow something
  CHECK(grown_total > 50000);  // and the growth is not a pixel here and there
}

TEST_CASE("connected growth: any_part_in finds a 255 at any offset, and only a 255") {
  for (size_t count = 0; count <= 19; ++count) {
    for (size_t at = 0; at < count; ++at) {
      std::vector<uint8_t> bytes(count, 254);
      CHECK_FALSE(artseg::segment::any_part_in(bytes.data(), count));
      bytes[at] = 255;
      CHECK(artseg::segment::any_part_in(bytes.data(), count));
      bytes[at] = 1;
      CHECK_FALSE(artseg::segment::any_part_in(bytes.data(), count));
    }
  }
}
