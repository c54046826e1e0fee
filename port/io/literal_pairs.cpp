#include "io/literal_pairs.hpp"

namespace artseg::io {

void build_literal_pairs(const HuffmanDecodeTable& literal_length, LiteralPairs& pairs) {
  namespace he = huffman_entry;
  constexpr uint32_t kBits = LiteralPairs::kPairBits;
  for (uint32_t i = 0; i < pairs.entries.size(); ++i) {
    uint32_t entry = 0;
    const uint32_t a = literal_length.primary[i];
    if (he::kind(a) == he::kLiteral) {
      const uint32_t first_bits = he::code_bits(a);
      const uint32_t b = literal_length.primary[i >> first_bits];
      const uint32_t second_bits = he::code_bits(b);
      if (he::kind(b) == he::kLiteral && second_bits <= kBits - first_bits) {
        entry = LiteralPairs::kPairFlag | (first_bits + second_bits) << 16 | he::value(b) << 8 | he::value(a);
      }
    }
    pairs.entries[i] = entry;
  }
}

}  // namespace artseg::io
