#include "io/huffman_decode_table.hpp"

#include <string>

#include "io/codec_error.hpp"

namespace artseg::io {
namespace {

constexpr int kMaxBits = deflate_format::kMaxCodeBits;

// The low `bits` bits of `code`, in reverse order: a Huffman code's first bit is
// its most significant one, and inflate's bit buffer holds the first bit lowest.
uint32_t reversed(uint32_t code, int bits) {
  uint32_t r = 0;
  for (int k = 0; k < bits; ++k) {
    r = r << 1 | (code & 1u);
    code >>= 1;
  }
  return r;
}

}  // namespace

void build_huffman_decode_table(HuffmanDecodeTable& table, const uint8_t* lengths, int symbols, int primary_bits,
                                const uint32_t* symbol_entries, const char* alphabet) {
  namespace he = huffman_entry;
  table.primary_bits = primary_bits;
  std::array<uint16_t, kMaxBits + 1> count{};
  for (int s = 0; s < symbols; ++s) ++count[lengths[s]];
  count[0] = 0;
  // Kraft: the code space left after each length must never go negative.
  int left = 1;
  int codes = 0;
  for (int len = 1; len <= kMaxBits; ++len) {
    left = 2 * left - count[static_cast<size_t>(len)];
    codes += count[static_cast<size_t>(len)];
    if (left < 0) throw CodecError(std::string("over-subscribed ") + alphabet + " Huffman code");
  }
  if (left > 0 && codes > 1) throw CodecError(std::string("incomplete ") + alphabet + " Huffman code");

  // Canonical order: by length, then by symbol (section 3.2.2).
  std::array<uint16_t, kMaxBits + 2> offset{};
  for (int len = 1; len <= kMaxBits; ++len) {
    offset[static_cast<size_t>(len + 1)] = static_cast<uint16_t>(offset[static_cast<size_t>(len)] + count[static_cast<size_t>(len)]);
  }
  std::array<uint16_t, HuffmanDecodeTable::kMaxSymbols> sorted{};
  for (int s = 0; s < symbols; ++s) {
    if (lengths[s] != 0) sorted[offset[lengths[s]]++] = static_cast<uint16_t>(s);
  }

  const size_t primary_size = size_t{1} << primary_bits;
  const uint32_t invalid = he::make(he::kInvalid, 0, 0);
  for (size_t i = 0; i < primary_size; ++i) table.primary[i] = invalid;
  const int secondary_bits = kMaxBits - primary_bits;
  const size_t secondary_size = size_t{1} << secondary_bits;
  size_t long_codes = 0;
  for (int len = primary_bits + 1; len <= kMaxBits; ++len) long_codes += count[static_cast<size_t>(len)];
  if ((long_codes << secondary_bits) > HuffmanDecodeTable::kSecondaryEntries) {
    throw CodecError(std::string("internal: the ") + alphabet + " Huffman table has no room for its long codes");
  }
  size_t secondary_used = 0;
  uint32_t code = 0;
  size_t index = 0;
  for (int len = 1; len <= kMaxBits; ++len) {
    for (int k = 0; k < count[static_cast<size_t>(len)]; ++k, ++index, ++code) {
      const uint32_t entry = symbol_entries[sorted[index]] | static_cast<uint32_t>(len);
      const uint32_t bits = reversed(code, len);
      if (len <= primary_bits) {
        for (size_t i = bits; i < primary_size; i += size_t{1} << len) table.primary[i] = entry;
        continue;
      }
      // A long code: its first primary_bits bits select the secondary table
      // (made when the prefix first appears), the rest index it.
      const size_t prefix = bits & (primary_size - 1);
      if (he::kind(table.primary[prefix]) != he::kLong) {
        table.primary[prefix] = he::make(he::kLong, static_cast<uint32_t>(secondary_used), 0);
        for (size_t i = 0; i < secondary_size; ++i) table.secondary[secondary_used + i] = invalid;
        secondary_used += secondary_size;
      }
      uint32_t* sub = table.secondary.data() + he::value(table.primary[prefix]);
      for (size_t i = bits >> primary_bits; i < secondary_size; i += size_t{1} << (len - primary_bits)) sub[i] = entry;
    }
    code <<= 1;
  }
}

}  // namespace artseg::io
