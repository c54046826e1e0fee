// The decoded inputs of pushed frames, kept for the mask stage so that it does
// not decode a frame a second time when the estimator no longer buffers it
// (it keeps 15 of a recording's frames). Bounded: frames are kept while their
// bytes fit a budget; a frame not kept is read from its files again.
// The person mask is kept as one bit a pixel (cloud::pack_mask_bits): the
// estimator reads only whether a mask value is non-zero, so the bits give the
// same masks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/recording.hpp"

namespace artseg::app {

class HeldFrames {
 public:
  // budget_bytes: the most the depth and mask bits of the held frames may take.
  HeldFrames(size_t frame_count, size_t budget_bytes);

  // Keeps the frame's depth (and person mask, if given) when it fits the
  // budget. A person mask of another size than the depth image is not held
  // (the recording reader refuses such frames; this guards the unpacking).
  void hold(size_t position, const io::DepthImage& depth, const io::MaskImage* person_mask);
  bool held(size_t position) const { return frames_[position].held; }
  const io::DepthImage& depth(size_t position) const { return frames_[position].depth; }
  bool has_person_mask(size_t position) const { return frames_[position].has_person_mask; }
  // The held person mask unpacked into `values` (width x height bytes, 0 or 1;
  // all 0 for a frame held without a mask, empty for one not held).
  void person_mask(size_t position, std::vector<uint8_t>& values) const;
  // Frees a frame once the mask stage is done with it.
  void release(size_t position);
  size_t bytes_held() const { return bytes_held_; }

 private:
  struct Held {
    bool held = false;
    bool has_person_mask = false;
    io::DepthImage depth;
    std::vector<uint8_t> person_bits;  // cloud::pack_mask_bits
  };
  static size_t bytes_of(const Held& h);

  std::vector<Held> frames_;
  size_t budget_bytes_;
  size_t bytes_held_ = 0;
};

}  // namespace artseg::app
