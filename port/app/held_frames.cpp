#include "app/held_frames.hpp"

namespace artseg::app {

HeldFrames::HeldFrames(size_t frame_count, size_t budget_bytes) : frames_(frame_count), budget_bytes_(budget_bytes) {}

size_t HeldFrames::bytes_of(const Held& h) {
  return h.depth.counts.size() * sizeof(uint16_t) + h.person_bits.size() * sizeof(uint64_t);
}

void HeldFrames::hold(size_t position, const io::DepthImage& depth, const io::MaskImage* person_mask) {
  Held& h = frames_[position];
  release(position);
  const size_t pixels = depth.counts.size();
  const size_t words = person_mask != nullptr ? (person_mask->values.size() + 63) / 64 : 0;
  const size_t bytes = pixels * sizeof(uint16_t) + words * sizeof(uint64_t);
  if (bytes > budget_bytes_ - bytes_held_) return;
  h.depth = depth;
  if (person_mask != nullptr) {
    h.person_bits.assign(words, 0);
    const std::vector<uint8_t>& values = person_mask->values;
    for (size_t i = 0; i < values.size(); ++i) {
      if (values[i] != 0) h.person_bits[i / 64] |= uint64_t{1} << (i % 64);
    }
    h.has_person_mask = true;
  }
  h.held = true;
  bytes_held_ += bytes_of(h);
}

void HeldFrames::person_mask(size_t position, std::vector<uint8_t>& values) const {
  const Held& h = frames_[position];
  values.resize(h.depth.counts.size());
  for (size_t i = 0; i < values.size(); ++i) values[i] = static_cast<uint8_t>((h.person_bits[i / 64] >> (i % 64)) & 1u);
}

void HeldFrames::release(size_t position) {
  Held& h = frames_[position];
  if (!h.held) return;
  bytes_held_ -= bytes_of(h);
  h = Held{};
}

}  // namespace artseg::app
