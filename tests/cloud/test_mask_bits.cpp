#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "cloud/mask_bits.hpp"

using artseg::Span;
using artseg::cloud::pack_mask_bits;

TEST_CASE("pack_mask_bits sets bit k % 8 of byte k / 8 for each set pixel, like a bit-by-bit loop") {
  std::mt19937_64 rng(12);
  // Widths: multiples of 16 (the SSE2 blocks), of 8 only (a scalar tail), and
  // not of 8 (rows that start inside a byte).
  for (int width : {512, 40, 24, 8, 37, 1}) {
    for (int height : {1, 5, 13}) {
      const size_t stride = static_cast<size_t>(width) + 5;  // the padding set: it must not leak in
      std::vector<uint8_t> mask(stride * static_cast<size_t>(height), 7);
      for (uint8_t& m : mask) m = (rng() % 3 == 0) ? static_cast<uint8_t>(rng() % 256) : 0;
      for (int v = 0; v < height; ++v)
        for (size_t u = static_cast<size_t>(width); u < stride; ++u) mask[static_cast<size_t>(v) * stride + u] = 1;
      const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
      std::vector<uint8_t> expected((pixels + 7) / 8, 0);
      for (int v = 0; v < height; ++v) {
        for (int u = 0; u < width; ++u) {
          if (mask[static_cast<size_t>(v) * stride + static_cast<size_t>(u)] == 0) continue;
          const size_t k = static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
          expected[k / 8] = static_cast<uint8_t>(expected[k / 8] | (1u << (k % 8)));
        }
      }
      std::vector<uint8_t> bits(expected.size(), 0xa5);  // stale bits: they must be cleared
      pack_mask_bits(mask.data(), stride, width, height, Span<uint8_t>(bits.data(), bits.size()));
      INFO("width " << width << " height " << height);
      REQUIRE(bits == expected);
    }
  }
}
