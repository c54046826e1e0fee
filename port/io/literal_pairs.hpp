// Two literals decoded by one lookup: inflate's fast path for depth images,
// which are nearly all literals (a 512x424 frame: ~400,000 literals, ~6,000
// matches), often with short codes (the high bytes of PNG-filtered depth
// counts are mostly 0x00 or 0xFF).
//
// For each value i of the next kPairBits input bits (first bit lowest), the
// entry says whether those bits begin with two complete literal codes and, if
// so, gives both bytes and their total code length. It is built from the
// literal/length table's primary entries: the first code is the entry at i
// (a literal of length L1 <= kPairBits); the second is the entry at i >> L1,
// which holds for any following bits exactly when its length L2 is at most
// kPairBits - L1 (a code's entry depends only on its own L2 bits). So a pair
// entry decodes what two single lookups would.
#pragma once

#include <array>
#include <cstdint>

#include "io/huffman_decode_table.hpp"

namespace artseg::io {

struct LiteralPairs {
  static constexpr int kPairBits = HuffmanDecodeTable::kMaxPrimaryBits;
  // Bit 31 set: a pair; bits 0-7 the first byte, 8-15 the second, 16-20 the
  // two codes' total length in bits. 0: not a pair (decode one symbol).
  std::array<uint32_t, size_t{1} << kPairBits> entries{};

  static constexpr uint32_t kPairFlag = 0x80000000u;
  static constexpr bool is_pair(uint32_t e) { return (e & kPairFlag) != 0; }
  static constexpr uint32_t first(uint32_t e) { return e & 0xFFu; }
  static constexpr uint32_t second(uint32_t e) { return (e >> 8) & 0xFFu; }
  static constexpr uint32_t total_bits(uint32_t e) { return (e >> 16) & 0x1Fu; }
};

// Fills pairs from literal_length, whose primary_bits must be kPairBits.
void build_literal_pairs(const HuffmanDecodeTable& literal_length, LiteralPairs& pairs);

}  // namespace artseg::io
