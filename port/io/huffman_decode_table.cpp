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
  table.primary_bits = primary_bits;
  table.symbol_entries = symbol_entries;
  table.count.fill(0);
  for (int s = 0; s < symbols; ++s) ++table.count[lengths[s]];
  table.count[0] = 0;
  // Kraft: the code space left after each length must never go negative.
  int left = 1;
  int codes = 0;
  for (int len = 1; len <= kMaxBits; ++len) {
    left = 2 * left - table.count[static_cast<size_t>(len)];
    codes += table.count[static_cast<size_t>(len)];
    if (left < 0) throw CodecError(std::string("over-subscribed ") + alphabet + " Huffman code");
  }
  if (left > 0 && codes > 1) throw CodecError(std::string("incomplete ") + alphabet + " Huffman code");

  // Canonical order: by length, then by symbol (section 3.2.2).
  std::array<uint16_t, kMaxBits + 2> offset{};
  for (int len = 1; len <= kMaxBits; ++len) {
    offset[static_cast<size_t>(len + 1)] =
        static_cast<uint16_t>(offset[static_cast<size_t>(len)] + table.count[static_cast<size_t>(len)]);
  }
  for (int s = 0; s < symbols; ++s) {
    if (lengths[s] != 0) table.sorted[offset[lengths[s]]++] = static_cast<uint16_t>(s);
  }

  const size_t primary_size = size_t{1} << primary_bits;
  const uint32_t unfilled = left == 0 ? huffman_entry::make(huffman_entry::kLong, 0, 0)
                                      : huffman_entry::make(huffman_entry::kInvalid, 0, 0);
  for (size_t i = 0; i < primary_size; ++i) table.primary[i] = unfilled;
  uint32_t code = 0;
  size_t index = 0;
  for (int len = 1; len <= primary_bits; ++len) {
    for (int k = 0; k < table.count[static_cast<size_t>(len)]; ++k, ++index, ++code) {
      const uint32_t entry = symbol_entries[table.sorted[index]] | static_cast<uint32_t>(len);
      for (size_t i = reversed(code, len); i < primary_size; i += size_t{1} << len) table.primary[i] = entry;
    }
    code <<= 1;
  }
}

uint32_t decode_long_code(const HuffmanDecodeTable& table, uint64_t bits) {
  int code = 0;   // the bits read so far, first bit most significant
  int first = 0;  // the first code of this length
  int index = 0;  // its position in canonical order
  for (int len = 1; len <= kMaxBits; ++len) {
    code |= static_cast<int>(bits & 1u);
    bits >>= 1;
    const int count = table.count[static_cast<size_t>(len)];
    if (code - first < count) {
      return table.symbol_entries[table.sorted[static_cast<size_t>(index + code - first)]] |
             static_cast<uint32_t>(len);
    }
    index += count;
    first = (first + count) << 1;
    code <<= 1;
  }
  return huffman_entry::make(huffman_entry::kInvalid, 0, 0);
}

}  // namespace artseg::io
