// Which frame of a recording the benchmark pushes as number k of `pushes`.
#pragma once

#include <cstddef>

namespace artseg::bench {

// The recording played forward, backward, forward... (the motion stays continuous).
inline size_t ping_pong_index(size_t k, size_t frame_count) {
  if (frame_count < 2) return 0;
  const size_t period = 2 * (frame_count - 1);
  const size_t phase = k % period;
  return phase < frame_count ? phase : period - phase;
}

// Fewer pushes than frames take frames evenly spaced over the whole recording,
// first and last included (the same manipulation seen by a slower camera: its
// first frames alone may not move at all); more pushes play it back and forth.
inline size_t pushed_frame_index(size_t k, size_t pushes, size_t frame_count) {
  if (pushes >= frame_count) return ping_pong_index(k, frame_count);
  if (pushes < 2) return 0;
  return k * (frame_count - 1) / (pushes - 1);
}

}  // namespace artseg::bench
