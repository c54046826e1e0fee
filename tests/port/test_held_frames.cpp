// HeldFrames: the depth and person mask handed back as they were pushed (the
// mask as 0/1, the estimator reads only non-zero), within the byte budget.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "app/held_frames.hpp"

namespace artseg {
namespace {

io::DepthImage random_depth(std::mt19937_64& rng, int w, int h) {
  io::DepthImage d{w, h, std::vector<uint16_t>(static_cast<size_t>(w * h))};
  for (uint16_t& c : d.counts) c = static_cast<uint16_t>(rng());
  return d;
}

bool same_counts(const app::HeldFrames& held, size_t position, const io::DepthImage& d) {
  const uint16_t* counts = held.depth_counts(position);
  return counts != nullptr && std::equal(d.counts.begin(), d.counts.end(), counts);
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
  CHECK(same_counts(held, 0, d0));
  CHECK(same_counts(held, 1, d1));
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
  CHECK(same_counts(held, 2, d2));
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

// Every frame of the recording's size fits the budget: the frames go into the
// huge-page slots and come back as pushed, the same as from the heap; a frame
// of another size is held from the heap.
TEST_CASE("HeldFrames: the slots hold what the heap would") {
  std::mt19937_64 rng(1217);
  const int w = 37, h = 11;
  const size_t depth_bytes = size_t{2} * w * h;
  const size_t mask_bytes = (static_cast<size_t>(w * h) + 7) / 8;
  const size_t budget = 3 * (depth_bytes + mask_bytes) + 64;
  app::HeldFrames slots(3, budget, w, h, true);
  app::HeldFrames heap(3, budget);
  CHECK(slots.uses_slots());
  CHECK_FALSE(heap.uses_slots());
  CHECK_FALSE(app::HeldFrames(4, budget, w, h, true).uses_slots());  // 4 frames do not fit: no slots
  std::vector<io::DepthImage> depths;
  for (int k = 0; k < 3; ++k) depths.push_back(random_depth(rng, w, h));
  io::MaskImage m{w, h, std::vector<uint8_t>(static_cast<size_t>(w * h))};
  for (uint8_t& v : m.values) v = static_cast<uint8_t>(rng() % 2 == 0 ? 200 : 0);
  for (size_t k = 0; k < 3; ++k) {
    const io::MaskImage* mask = k == 1 ? nullptr : &m;
    slots.hold(k, depths[k], mask);
    heap.hold(k, depths[k], mask);
  }
  CHECK(slots.bytes_held() == heap.bytes_held());
  std::vector<uint8_t> from_slots, from_heap;
  for (size_t k = 0; k < 3; ++k) {
    CHECK(slots.held(k));
    CHECK(same_counts(slots, k, depths[k]));
    CHECK(slots.has_person_mask(k) == heap.has_person_mask(k));
    slots.person_mask(k, from_slots);
    heap.person_mask(k, from_heap);
    CHECK(from_slots == from_heap);
  }
  slots.release(0);
  CHECK_FALSE(slots.held(0));
  CHECK(slots.depth_counts(0) == nullptr);
  const io::DepthImage other = random_depth(rng, w - 1, h);  // another size: from the heap
  slots.hold(0, other, nullptr);
  CHECK(slots.held(0));
  CHECK(same_counts(slots, 0, other));
}

// Frames of about 2 MiB, released in order as the mask stage does: the huge
// pages below the lowest slot still held are given back, and the frames still
// held, and a frame held again in given-back memory, read as pushed.
TEST_CASE("HeldFrames: slots given back as frames are released keep the held ones") {
  std::mt19937_64 rng(1229);
  const int w = 1024, h = 1100;
  const size_t frame_bytes = size_t{2} * w * h + (static_cast<size_t>(w * h) + 7) / 8;
  app::HeldFrames held(4, 4 * frame_bytes, w, h, true);
  REQUIRE(held.uses_slots());
  std::vector<io::DepthImage> depths;
  io::MaskImage m{w, h, std::vector<uint8_t>(static_cast<size_t>(w * h))};
  for (uint8_t& v : m.values) v = static_cast<uint8_t>(rng() % 5 == 0 ? 255 : 0);
  for (size_t k = 0; k < 4; ++k) {
    depths.push_back(random_depth(rng, w, h));
    held.hold(k, depths[k], &m);
  }
  std::vector<uint8_t> values;
  for (size_t k = 0; k < 3; ++k) {
    held.release(k);
    for (size_t j = k + 1; j < 4; ++j) {
      CHECK(same_counts(held, j, depths[j]));
      held.person_mask(j, values);
      REQUIRE(values.size() == m.values.size());
      CHECK(std::equal(values.begin(), values.end(), m.values.begin(),
                       [](uint8_t bit, uint8_t value) { return (bit != 0) == (value != 0); }));
    }
  }
  held.hold(0, depths[0], nullptr);  // into memory given back
  CHECK(same_counts(held, 0, depths[0]));
  CHECK(same_counts(held, 3, depths[3]));
}

}  // namespace
}  // namespace artseg
