// The lookup table of one canonical Huffman code (RFC 1951 section 3.2.2) for
// inflate: a primary table indexed by the next `primary_bits` input bits (the
// code's bits arrive first-bit-lowest) gives the decoded entry at once; a code
// longer than the primary index has, in its first `primary_bits` bits, an entry
// that points at a secondary table indexed by the next 15 - primary_bits bits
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
inline constexpr uint32_t kLong = 3;     // a prefix of longer codes; value: its secondary table's offset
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
  // A secondary table per distinct primary prefix of the long codes: at most
  // one per symbol, each of 2^(15 - primary_bits) entries (the largest case:
  // 288 literal/length symbols at 11 primary bits; distances, 32 at 9 bits, need 2,048).
  static constexpr size_t kSecondaryEntries = size_t{kMaxSymbols} << (deflate_format::kMaxCodeBits - kMaxPrimaryBits);

  int primary_bits = 0;
  std::array<uint32_t, size_t{1} << kMaxPrimaryBits> primary{};
  // Filled only where a kLong entry points (not zeroed: written before read).
  std::array<uint32_t, kSecondaryEntries> secondary;
};

// Builds the table of the code with the given lengths (0 = symbol unused) of
// `symbols` symbols. CodecError if the lengths over-subscribe the code space,
// or leave part of it unused while more than one symbol has a code (an
// incomplete code; zero or one code is allowed, and a missing code is an error
// only when the data uses it). Entries are symbol_entries[symbol] with the
// code length in bits 0-7.
void build_huffman_decode_table(HuffmanDecodeTable& table, const uint8_t* lengths, int symbols, int primary_bits,
                                const uint32_t* symbol_entries, const char* alphabet);

// The entry of a code longer than the primary index, whose primary entry is
// `prefix_entry` (kind kLong), from `bits` (the next input bits, first bit
// lowest); its code length is filled in. An entry of kind kInvalid if no code matches.
inline uint32_t decode_long_code(const HuffmanDecodeTable& table, uint32_t prefix_entry, uint64_t bits) {
  const unsigned secondary_bits = static_cast<unsigned>(deflate_format::kMaxCodeBits - table.primary_bits);
  const size_t index = static_cast<size_t>((bits >> table.primary_bits) & ((uint64_t{1} << secondary_bits) - 1));
  return table.secondary[huffman_entry::value(prefix_entry) + index];
}

}  // namespace artseg::io
