// The benchmark's push order (port/bench/push_order.hpp): a sweep point with
// fewer pushes than recorded frames must still see the whole manipulation.
#include <catch2/catch.hpp>

#include <vector>

#include "bench/push_order.hpp"

using artseg::bench::ping_pong_index;
using artseg::bench::pushed_frame_index;

TEST_CASE("ping-pong playback turns at both ends without repeating the end frames") {
  const std::vector<size_t> expected{0, 1, 2, 3, 2, 1, 0, 1, 2, 3, 2};
  for (size_t k = 0; k < expected.size(); ++k) CHECK(ping_pong_index(k, 4) == expected[k]);
  CHECK(ping_pong_index(7, 1) == 0);
  CHECK(ping_pong_index(7, 0) == 0);
}

TEST_CASE("fewer pushes than frames spread over the whole recording, in order") {
  for (const size_t frames : {size_t{31}, size_t{300}, size_t{301}}) {
    for (const size_t pushes : {size_t{2}, size_t{3}, size_t{30}, frames - 1}) {
      INFO("frames " << frames << " pushes " << pushes);
      CHECK(pushed_frame_index(0, pushes, frames) == 0);
      CHECK(pushed_frame_index(pushes - 1, pushes, frames) == frames - 1);
      for (size_t k = 1; k < pushes; ++k) {
        const size_t a = pushed_frame_index(k - 1, pushes, frames);
        const size_t b = pushed_frame_index(k, pushes, frames);
        CHECK(b > a);                               // strictly forward: no frame twice
        CHECK(b - a <= (frames - 1) / (pushes - 1) + 1);  // evenly: no gap more than a step
      }
    }
  }
  CHECK(pushed_frame_index(0, 1, 300) == 0);
}

TEST_CASE("as many pushes as frames or more play the recording back and forth") {
  for (size_t k = 0; k < 900; ++k) CHECK(pushed_frame_index(k, 900, 300) == ping_pong_index(k, 300));
  for (size_t k = 0; k < 300; ++k) CHECK(pushed_frame_index(k, 300, 300) == k);
}
