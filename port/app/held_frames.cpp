#include "app/held_frames.hpp"

#include <algorithm>

#include "cloud/mask_bits.hpp"

namespace artseg::app {

HeldFrames::HeldFrames(size_t frame_count, size_t budget_bytes, int width, int height, bool with_person_masks)
    : frames_(frame_count), budget_bytes_(budget_bytes) {
  if (frame_count == 0 || width <= 0 || height <= 0) return;
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  const size_t mask_bytes = with_person_masks ? cloud::mask_bit_bytes(width, height) : 0;
  // Depth first in a slot: keep every slot's counts 2-byte aligned.
  const size_t slot = (pixels * sizeof(uint16_t) + mask_bytes + 1) / 2 * 2;
  if (slot > budget_bytes / frame_count) return;  // not every frame fits: no slots
  slots_ = std::make_unique<EstimatorMemory>(slot * frame_count);
  if (slots_->data() == nullptr) {
    slots_.reset();  // the heap path below serves
    return;
  }
  slot_width_ = width;
  slot_height_ = height;
  slot_bytes_ = slot;
}

void HeldFrames::hold(size_t position, const io::DepthImage& depth, const io::MaskImage* person_mask) {
  release(position);
  Held& h = frames_[position];
  if (person_mask != nullptr && (person_mask->width != depth.width || person_mask->height != depth.height ||
                                 person_mask->values.size() != depth.counts.size())) {
    return;
  }
  const size_t pixels = depth.counts.size();
  const size_t mask_bytes = person_mask != nullptr ? cloud::mask_bit_bytes(depth.width, depth.height) : 0;
  const size_t bytes = pixels * sizeof(uint16_t) + mask_bytes;
  if (bytes > budget_bytes_ - bytes_held_) return;
  const bool in_slot = uses_slots() && depth.width == slot_width_ && depth.height == slot_height_ &&
                       bytes <= slot_bytes_;
  uint16_t* counts = nullptr;
  if (in_slot) {
    auto* slot = static_cast<uint8_t*>(slots_->data()) + position * slot_bytes_;
    counts = reinterpret_cast<uint16_t*>(slot);
    h.bits = slot + pixels * sizeof(uint16_t);
  } else {
    h.own_counts.resize(pixels);
    h.own_bits.resize(mask_bytes);
    counts = h.own_counts.data();
    h.bits = h.own_bits.data();
  }
  std::copy(depth.counts.begin(), depth.counts.end(), counts);
  h.counts = counts;
  h.pixels = pixels;
  if (person_mask != nullptr) {
    cloud::pack_mask_bits(person_mask->values.data(), static_cast<size_t>(person_mask->width), person_mask->width,
                          person_mask->height, Span<uint8_t>(h.bits, mask_bytes));
    h.bit_bytes = mask_bytes;
    h.has_person_mask = true;
  }
  h.held = true;
  bytes_held_ += bytes;
}

void HeldFrames::person_mask(size_t position, std::vector<uint8_t>& values) const {
  const Held& h = frames_[position];
  values.resize(h.held ? h.pixels : 0);
  cloud::unpack_mask_bits(Span<const uint8_t>(h.bits, h.bit_bytes), Span<uint8_t>(values.data(), values.size()));
}

void HeldFrames::release(size_t position) {
  Held& h = frames_[position];
  if (!h.held) return;
  bytes_held_ -= h.pixels * sizeof(uint16_t) + h.bit_bytes;
  h = Held{};
  if (uses_slots()) discard_free_slots();
}

// A slot below free_below_ held again later (hold after release) lies in
// memory given back already, which it touches anew; it is not given back
// twice, so discarding never reaches a held slot.
void HeldFrames::discard_free_slots() {
  while (free_below_ < frames_.size() && !frames_[free_below_].held) ++free_below_;
  const size_t free_bytes = free_below_ * slot_bytes_;
  if (free_bytes <= discarded_bytes_) return;
  slots_->discard(discarded_bytes_, free_bytes - discarded_bytes_);
  discarded_bytes_ = free_bytes / kHugePageBytes * kHugePageBytes;
}

}  // namespace artseg::app
