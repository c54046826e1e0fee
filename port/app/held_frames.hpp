// The decoded inputs of pushed frames, kept for the mask stage so that it does
// not decode a frame a second time when the estimator no longer buffers it
// (it keeps 15 of a recording's frames). Bounded: frames are kept while their
// bytes fit a budget; a frame not kept is read from its files again.
// The person mask is kept as one bit a pixel (cloud::pack_mask_bits): the
// estimator reads only whether a mask value is non-zero, so the bits give the
// same masks.
//
// When every frame of the recording's image size fits the budget, the frames
// are copied into slots of one block of memory backed by transparent huge
// pages (EstimatorMemory): a Kinect v2 recording's 30 frames are ~14 MB, which
// in 4 KiB pages were ~3,000 first-touch page faults of the CLI's run. A
// recording that does not fit keeps each held frame in its own heap memory,
// which the frames read again later reuse once the held ones are released.
// The mask stage releases frames in order while its output masks pile up: the
// whole huge pages below the lowest slot still held go back to the kernel as
// they free up, so the slots hold no more memory at the peak than per-frame
// copies freed one by one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/estimator_memory.hpp"
#include "io/recording.hpp"

namespace artseg::app {

class HeldFrames {
 public:
  // budget_bytes: the most the depth and mask bits of the held frames may
  // take. width x height: the recording's image size, for the slots (0: no
  // slots); with_person_masks: whether slots leave room for mask bits.
  HeldFrames(size_t frame_count, size_t budget_bytes, int width = 0, int height = 0,
             bool with_person_masks = false);

  // Keeps the frame's depth (and person mask, if given) when it fits the
  // budget. A person mask of another size than the depth image is not held
  // (the recording reader refuses such frames; this guards the unpacking).
  void hold(size_t position, const io::DepthImage& depth, const io::MaskImage* person_mask);
  bool held(size_t position) const { return frames_[position].held; }
  // The held depth counts (width x height of the frame as held), or null.
  const uint16_t* depth_counts(size_t position) const { return frames_[position].counts; }
  bool has_person_mask(size_t position) const { return frames_[position].has_person_mask; }
  // The held person mask unpacked into `values` (width x height bytes, 0 or 1;
  // all 0 for a frame held without a mask, empty for one not held).
  void person_mask(size_t position, std::vector<uint8_t>& values) const;
  // Frees a frame once the mask stage is done with it.
  void release(size_t position);
  size_t bytes_held() const { return bytes_held_; }
  // Whether the frames go into the huge-page slots (see above).
  bool uses_slots() const { return slots_ != nullptr && slots_->data() != nullptr; }

 private:
  struct Held {
    bool held = false;
    bool has_person_mask = false;
    size_t pixels = 0;
    const uint16_t* counts = nullptr;  // into a slot or own_counts
    uint8_t* bits = nullptr;           // into a slot or own_bits; cloud::pack_mask_bits
    size_t bit_bytes = 0;
    std::vector<uint16_t> own_counts;
    std::vector<uint8_t> own_bits;
  };

  std::vector<Held> frames_;
  size_t budget_bytes_;
  size_t bytes_held_ = 0;
  // The slots: frame k's depth at k * slot_bytes_, its mask bits after it.
  int slot_width_ = 0, slot_height_ = 0;
  size_t slot_bytes_ = 0;
  std::unique_ptr<EstimatorMemory> slots_;
  // Slots below this one are not held (as of the last release), and the
  // block's bytes below discarded_bytes_ were given back (EstimatorMemory::discard).
  size_t free_below_ = 0;
  size_t discarded_bytes_ = 0;
  void discard_free_slots();
};

}  // namespace artseg::app
