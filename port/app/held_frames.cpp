#include "app/held_frames.hpp"

#include "cloud/mask_bits.hpp"

namespace artseg::app {

HeldFrames::HeldFrames(size_t frame_count, size_t budget_bytes) : frames_(frame_count), budget_bytes_(budget_bytes) {}

size_t HeldFrames::bytes_of(const Held& h) {
  return h.depth.counts.size() * sizeof(uint16_t) + h.person_bits.size();
}

void HeldFrames::hold(size_t position, const io::DepthImage& depth, const io::MaskImage* person_mask) {
  Held& h = frames_[position];
  release(position);
  if (person_mask != nullptr && (person_mask->width != depth.width || person_mask->height != depth.height ||
                                 person_mask->values.size() != depth.counts.size())) {
    return;
  }
  const size_t pixels = depth.counts.size();
  const size_t mask_bytes = person_mask != nullptr ? cloud::mask_bit_bytes(depth.width, depth.height) : 0;
  const size_t bytes = pixels * sizeof(uint16_t) + mask_bytes;
  if (bytes > budget_bytes_ - bytes_held_) return;
  h.depth = depth;
  if (person_mask != nullptr) {
    h.person_bits.resize(mask_bytes);
    cloud::pack_mask_bits(person_mask->values.data(), static_cast<size_t>(person_mask->width), person_mask->width,
                          person_mask->height, Span<uint8_t>(h.person_bits.data(), h.person_bits.size()));
    h.has_person_mask = true;
  }
  h.held = true;
  bytes_held_ += bytes_of(h);
}

void HeldFrames::person_mask(size_t position, std::vector<uint8_t>& values) const {
  const Held& h = frames_[position];
  values.resize(h.depth.counts.size());
  cloud::unpack_mask_bits(Span<const uint8_t>(h.person_bits.data(), h.person_bits.size()),
                          Span<uint8_t>(values.data(), values.size()));
}

void HeldFrames::release(size_t position) {
  Held& h = frames_[position];
  if (!h.held) return;
  bytes_held_ -= bytes_of(h);
  h = Held{};
}

}  // namespace artseg::app
