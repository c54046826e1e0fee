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

TEST_CASE("pack_mask_bits into too few bytes writes only zeros; unpack_mask_bits undoes pack_mask_bits") {
  std::mt19937_64 rng(1224);
  const int width = 37, height = 5;  // 185 pixels: 24 bytes, the last one partly used
  std::vector<uint8_t> mask(static_cast<size_t>(width * height));
  for (uint8_t& m : mask) m = (rng() % 2 == 0) ? static_cast<uint8_t>(1 + rng() % 255) : 0;
  REQUIRE(artseg::cloud::mask_bit_bytes(width, height) == 24);
  CHECK(artseg::cloud::mask_bit_bytes(0, height) == 0);
  std::vector<uint8_t> short_bits(23, 0xff);
  pack_mask_bits(mask.data(), static_cast<size_t>(width), width, height, Span<uint8_t>(short_bits.data(), 23));
  CHECK(short_bits == std::vector<uint8_t>(23, 0));
  std::vector<uint8_t> bits(24);
  pack_mask_bits(mask.data(), static_cast<size_t>(width), width, height, Span<uint8_t>(bits.data(), bits.size()));
  std::vector<uint8_t> values(mask.size() + 20, 7);  // 20 beyond the mask's 185 pixels (13 beyond the bits' 192): 0
  artseg::cloud::unpack_mask_bits(Span<const uint8_t>(bits.data(), bits.size()), Span<uint8_t>(values.data(), values.size()));
  for (size_t k = 0; k < values.size(); ++k) {
    INFO("pixel " << k);
    CHECK(values[k] == (k < mask.size() && mask[k] != 0 ? 1 : 0));
  }
  // Every byte value, through the spread table.
  std::vector<uint8_t> every(256);
  for (size_t b = 0; b < every.size(); ++b) every[b] = static_cast<uint8_t>(b);
  std::vector<uint8_t> spread(every.size() * 8, 7);
  artseg::cloud::unpack_mask_bits(Span<const uint8_t>(every.data(), every.size()),
                                  Span<uint8_t>(spread.data(), spread.size()));
  for (size_t k = 0; k < spread.size(); ++k) REQUIRE(spread[k] == ((k / 8) >> (k % 8) & 1u));
  // Fewer values than bits, not a multiple of eight: the first 13 bits.
  std::vector<uint8_t> few(13, 7);
  artseg::cloud::unpack_mask_bits(Span<const uint8_t>(bits.data(), bits.size()), Span<uint8_t>(few.data(), few.size()));
  for (size_t k = 0; k < few.size(); ++k) CHECK(few[k] == (mask[k] != 0 ? 1 : 0));
}

TEST_CASE("set_nonzero_to gives on where the byte is not 0, like a per-byte loop, in place too") {
  std::mt19937_64 rng(1225);
  for (size_t n : {size_t{0}, size_t{1}, size_t{15}, size_t{16}, size_t{17}, size_t{47}, size_t{64}}) {
    std::vector<uint8_t> in(n);
    for (uint8_t& b : in) b = (rng() % 3 == 0) ? 0 : static_cast<uint8_t>(rng());
    std::vector<uint8_t> expected(n);
    for (size_t i = 0; i < n; ++i) expected[i] = in[i] != 0 ? 255 : 0;
    std::vector<uint8_t> out(n, 3);
    artseg::cloud::set_nonzero_to(in.data(), out.data(), n, 255);
    INFO("n " << n);
    CHECK(out == expected);
    artseg::cloud::set_nonzero_to(in.data(), in.data(), n, 255);
    CHECK(in == expected);
    artseg::cloud::set_nonzero_to(in.data(), in.data(), n, 1);
    for (size_t i = 0; i < n; ++i) CHECK(in[i] == (expected[i] != 0 ? 1 : 0));
  }
}
