// The lookup table of one canonical Huffman code (RFC 1951 section 3.2.2) for
// inflate: a primary table indexed by the next `primary_bits` input bits (the
// code's bits arrive first-bit-lowest) gives the decoded entry at once; codes
// longer than the primary index are decoded bit by bit from the code's counts
// (rare: such a symbol has a frequency below 2^-primary_bits).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "io/deflate_format.hpp"

namespace artseg::io {

// A decoded entry: bits 0-7 the code's length in bits, 8-11 the extra bits that
// follow it, 12-14 the kind, 16-31 the value (literal byte, base length, base
// distance or code-length symbol).
namespace huffman_entry {
inline constexpr uint32_t kLiteral = 0;  // also a code-length symbol
inline constexpr uint32_t kLength = 1;   // value: base match length
inline constexpr uint32_t kDistance = 1;  // value: base distance (distance alphabet)
inline constexpr uint32_t kEndOfBlock = 2;
inline constexpr uint32_t kLong = 3;     // a prefix of a code longer than the primary index
inline constexpr uint32_t kInvalid = 4;  // no code (incomplete code, or symbol 286/287, 30/31)

constexpr uint32_t make(uint32_t kind, uint32_t value, uint32_t extra_bits) {
  return value << 16 | kind << 12 | extra_bits << 8;
}
constexpr uint32_t code_bits(uint32_t e) { return e & 0xFFu; }
constexpr uint32_t extra_bits(uint32_t e) { return (e >> 8) & 0xFu; }
constexpr uint32_t kind(uint32_t e) { return (e >> 12) & 0x7u; }
constexpr uint32_t value(uint32_t e) { return e >> 16; }
}  // namespace huffman_entry

struct HuffmanDecodeTable {
  static constexpr int kMaxPrimaryBits = 11;
  static constexpr int kMaxSymbols = deflate_format::kLiteralLengthSymbols;

  int primary_bits = 0;
  std::array<uint32_t, size_t{1} << kMaxPrimaryBits> primary{};
  // For the bit-by-bit path: codes per length, symbols in canonical order, and
  // each symbol's entry (without its code length).
  std::array<uint16_t, deflate_format::kMaxCodeBits + 1> count{};
  std::array<uint16_t, kMaxSymbols> sorted{};
  const uint32_t* symbol_entries = nullptr;
};

// Builds the table of the code with the given lengths (0 = symbol unused) of
// `symbols` symbols. CodecError if the lengths over-subscribe the code space,
// or leave part of it unused while more than one symbol has a code (an
// incomplete code; zero or one code is allowed, and a missing code is an error
// only when the data uses it). `symbol_entries` outlives the table.
void build_huffman_decode_table(HuffmanDecodeTable& table, const uint8_t* lengths, int symbols, int primary_bits,
                                const uint32_t* symbol_entries, const char* alphabet);

// The entry of a code longer than the primary index, decoded bit by bit from
// `bits` (the next input bits, first bit lowest); its code length is filled in.
// An entry of kind kInvalid if no code matches.
uint32_t decode_long_code(const HuffmanDecodeTable& table, uint64_t bits);

}  // namespace artseg::io
