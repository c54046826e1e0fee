// HeldFrames: the depth and person mask handed back as they were pushed (the
// mask as 0/1, the estimator reads only non-zero), within the byte budget.
#include <catch2/catch.hpp>

#include <random>

#include "app/held_frames.hpp"

namespace artseg {
namespace {

io::DepthImage random_depth(std::mt19937_64& rng, int w, int h) {
  io::DepthImage d{w, h, std::vector<uint16_t>(static_cast<size_t>(w * h))};
  for (uint16_t& c : d.counts) c = static_cast<uint16_t>(rng());
  return d;
}

TEST_CASE("HeldFrames: frames back as pushed, within the budget") {
  std::mt19937_64 rng(1207);
  const int w = 37, h = 11;  // 407 pixels: the mask bits end inside a byte
  const size_t depth_bytes = size_t{2} * w * h;
  const size_t mask_bytes = (static_cast<size_t>(w * h) + 7) / 8;
  app::HeldFrames held(4, 2 * depth_bytes + mask_bytes);
  const io::DepthImage d0 = random_depth(rng, w, h), d1 = random_depth(rng, w, h), d2 = random_depth(rng, w, h);
  io::MaskImage m{w, h, std::vector<uint8_t>(static_cast<size_t>(w * h))};
  for (uint8_t& v : m.values) v = static_cast<uint8_t>(rng() % 3 == 0 ? rng() % 256 : 0);
  held.hold(0, d0, &m);
  held.hold(1, d1, nullptr);
  held.hold(2, d2, nullptr);  // over the budget: not held
  CHECK(held.held(0));
  CHECK(held.held(1));
  CHECK_FALSE(held.held(2));
  CHECK_FALSE(held.held(3));
  CHECK(held.bytes_held() == 2 * depth_bytes + mask_bytes);
  CHECK(held.depth(0).counts == d0.counts);
  CHECK(held.depth(1).counts == d1.counts);
  CHECK(held.has_person_mask(0));
  CHECK_FALSE(held.has_person_mask(1));
  std::vector<uint8_t> values;
  held.person_mask(0, values);
  REQUIRE(values.size() == m.values.size());
  for (size_t i = 0; i < values.size(); ++i) CHECK((values[i] != 0) == (m.values[i] != 0));
  held.release(0);
  CHECK_FALSE(held.held(0));
  CHECK(held.bytes_held() == depth_bytes);
  held.hold(2, d2, nullptr);  // room again
  CHECK(held.held(2));
  CHECK(held.depth(2).counts == d2.counts);
  held.person_mask(2, values);  // held without a mask: all 0
  CHECK(values == std::vector<uint8_t>(static_cast<size_t>(w * h), 0));
}

TEST_CASE("HeldFrames: a person mask of another size than the depth is not held") {
  std::mt19937_64 rng(1213);
  const int w = 16, h = 8;
  app::HeldFrames held(3, size_t{1} << 20);
  const io::DepthImage d = random_depth(rng, w, h);
  const io::MaskImage narrow{w - 1, h, std::vector<uint8_t>(static_cast<size_t>((w - 1) * h), 1)};
  const io::MaskImage short_values{w, h, std::vector<uint8_t>(static_cast<size_t>(w * h / 2), 1)};
  held.hold(0, d, &narrow);
  held.hold(1, d, &short_values);
  CHECK_FALSE(held.held(0));
  CHECK_FALSE(held.held(1));
  CHECK(held.bytes_held() == 0);
  std::vector<uint8_t> values(5, 9);
  held.person_mask(0, values);  // not held: nothing
  CHECK(values.empty());
}

}  // namespace
}  // namespace artseg
