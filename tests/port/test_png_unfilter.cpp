// unfilter_row (SSE2 Up and Sub, the carried-left loops) against the PNG
// specification's per-byte definitions (section 9.2), for every filter type,
// 1-8 bytes per pixel and row lengths around the 16-byte blocks.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>
#include <vector>

#include "io/png_filter.hpp"

namespace artseg {
namespace {

// The reconstruction of one row, byte by byte, as the specification states it.
std::vector<uint8_t> reference_unfilter(int type, std::vector<uint8_t> row, const std::vector<uint8_t>& prior,
                                        size_t bpp) {
  for (size_t i = 0; i < row.size(); ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0;
    const int b = prior[i];
    const int c = i >= bpp ? prior[i - bpp] : 0;
    int predictor = 0;
    if (type == 1) predictor = a;
    if (type == 2) predictor = b;
    if (type == 3) predictor = (a + b) / 2;
    if (type == 4) {
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    }
    row[i] = static_cast<uint8_t>(row[i] + predictor);
  }
  return row;
}

TEST_CASE("unfilter_row: every filter type as the specification defines it") {
  std::mt19937_64 rng(1208);
  for (size_t bpp = 1; bpp <= 8; ++bpp) {
    for (size_t pixels : {1u, 2u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 33u, 100u, 512u, 640u}) {
      const size_t n = pixels * bpp;
      for (int type = 0; type <= 4; ++type) {
        for (int trial = 0; trial < 3; ++trial) {
          std::vector<uint8_t> row(n), prior(n);
          for (uint8_t& x : row) x = static_cast<uint8_t>(rng());
          for (uint8_t& x : prior) x = static_cast<uint8_t>(rng());
          const std::vector<uint8_t> expected = reference_unfilter(type, row, prior, bpp);
          io::unfilter_row(static_cast<uint8_t>(type), row.data(), prior.data(), n, bpp);
          CAPTURE(bpp, n, type, trial);
          REQUIRE(row == expected);
        }
      }
    }
  }
}

}  // namespace
}  // namespace artseg
