// The inflate lookup table (primary entries plus secondary tables for codes
// longer than the primary index) against a bit-by-bit canonical decoder
// (RFC 1951 section 3.2.2, the form inflate used before the secondary tables),
// for every 15-bit input, on random complete codes up to 15 bits long; and
// inflate on a stream whose literals have such long codes and end at the very
// end of the output (the three-literals-per-refill path's last bytes).
// Also: no code, a lone short or long code, and the lengths the builder refuses;
// and the literal-pair table against two bit-by-bit decodes for every input.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "io/codec_error.hpp"
#include "io/deflate.hpp"
#include "io/huffman_code_lengths.hpp"
#include "io/huffman_decode_table.hpp"
#include "io/inflate.hpp"
#include "io/literal_pairs.hpp"

namespace artseg {
namespace {

namespace he = io::huffman_entry;
constexpr int kMaxBits = io::deflate_format::kMaxCodeBits;

// The canonical code of some lengths (RFC 1951 section 3.2.2): how many codes
// each length has, and the symbols in code order (by length, then symbol).
struct CanonicalCode {
  std::vector<int> count = std::vector<int>(kMaxBits + 1, 0);
  std::vector<int> sorted;
  explicit CanonicalCode(const std::vector<uint8_t>& lengths) {
    for (uint8_t len : lengths) ++count[len];
    count[0] = 0;
    for (int len = 1; len <= kMaxBits; ++len) {
      for (size_t s = 0; s < lengths.size(); ++s) {
        if (lengths[s] == len) sorted.push_back(static_cast<int>(s));
      }
    }
  }
  // The symbol and code length of the code at the start of `bits` (first bit
  // lowest), read one bit at a time; symbol -1 if no code matches.
  std::pair<int, int> decode_bit_by_bit(uint32_t bits) const {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len <= kMaxBits; ++len) {
      code |= static_cast<int>(bits & 1u);
      bits >>= 1;
      if (code - first < count[static_cast<size_t>(len)]) return {sorted[static_cast<size_t>(index + code - first)], len};
      index += count[static_cast<size_t>(len)];
      first = (first + count[static_cast<size_t>(len)]) << 1;
      code <<= 1;
    }
    return {-1, 0};
  }
};

// The table of `lengths` against the bit-by-bit decoder for every 15-bit input.
void check_table_against_canonical(const std::vector<uint8_t>& lengths, int primary_bits) {
  const int symbols = static_cast<int>(lengths.size());
  std::vector<uint32_t> entries(lengths.size());
  for (size_t s = 0; s < entries.size(); ++s) entries[s] = he::make(he::kLiteral, static_cast<uint32_t>(s), 0);
  io::HuffmanDecodeTable table;
  io::build_huffman_decode_table(table, lengths.data(), symbols, primary_bits, entries.data(), "test");
  const CanonicalCode canonical(lengths);
  for (uint32_t bits = 0; bits < (1u << kMaxBits); ++bits) {
    uint32_t e = table.primary[bits & ((1u << primary_bits) - 1)];
    if (he::kind(e) == he::kLong) e = io::decode_long_code(table, e, bits);
    const auto [symbol, len] = canonical.decode_bit_by_bit(bits);
    if (symbol < 0) {
      REQUIRE(he::kind(e) == he::kInvalid);
    } else {
      REQUIRE(he::kind(e) == he::kLiteral);
      REQUIRE(static_cast<int>(he::value(e)) == symbol);
      REQUIRE(static_cast<int>(he::code_bits(e)) == len);
    }
  }
}

// Frequencies falling geometrically (some symbols unused): long codes.
std::vector<uint32_t> skewed_frequencies(std::mt19937_64& rng, int symbols, double ratio) {
  std::vector<uint32_t> freq(static_cast<size_t>(symbols));
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  std::uniform_int_distribution<int> unused(0, 9);
  double f = 1e9;
  for (uint32_t& x : freq) {
    x = unused(rng) == 0 ? 0u : static_cast<uint32_t>(1.0 + f * jitter(rng));
    f *= ratio;
  }
  std::shuffle(freq.begin(), freq.end(), rng);
  return freq;
}

TEST_CASE("Huffman decode table: every 15-bit input decodes as the bit-by-bit canonical decoder does") {
  std::mt19937_64 rng(1205);
  struct Alphabet {
    int symbols;
    int primary_bits;
  };
  for (const Alphabet a : {Alphabet{288, 11}, Alphabet{32, 9}, Alphabet{19, 7}}) {
    int longest_seen = 0;
    for (int trial = 0; trial < 12; ++trial) {
      const double ratio = 0.55 + 0.03 * trial;
      const int max_bits = a.symbols == 19 ? 7 : kMaxBits;
      const std::vector<uint32_t> freq = skewed_frequencies(rng, a.symbols, ratio);
      std::vector<uint8_t> lengths(static_cast<size_t>(a.symbols));
      io::huffman_code_lengths(freq.data(), a.symbols, max_bits, lengths.data());
      int longest = 0;
      for (uint8_t len : lengths) longest = std::max(longest, static_cast<int>(len));
      longest_seen = std::max(longest_seen, longest);
      CAPTURE(a.symbols, trial, longest);
      check_table_against_canonical(lengths, a.primary_bits);
    }
    // The secondary tables were exercised (the code-length alphabet, at most 7 bits, has none).
    if (a.symbols != 19) CHECK(longest_seen > a.primary_bits);
  }
}

TEST_CASE("Huffman decode table: no code, one code (short or long), and the lengths it refuses") {
  std::vector<uint32_t> entries(288);
  for (size_t s = 0; s < entries.size(); ++s) entries[s] = he::make(he::kLiteral, static_cast<uint32_t>(s), 0);
  io::HuffmanDecodeTable table;
  const auto build = [&](const std::vector<uint8_t>& lengths, int primary_bits) {
    io::build_huffman_decode_table(table, lengths.data(), static_cast<int>(lengths.size()), primary_bits,
                                   entries.data(), "test");
  };
  SECTION("zero or one code: allowed (deflate's lone distance code), the rest of the space invalid") {
    std::vector<uint8_t> none(32, 0);
    check_table_against_canonical(none, 9);
    std::vector<uint8_t> one_short(32, 0);
    one_short[7] = 1;
    check_table_against_canonical(one_short, 9);
    std::vector<uint8_t> one_long(288, 0);
    one_long[200] = 13;  // past the 11 primary bits: through a secondary table
    check_table_against_canonical(one_long, 11);
    std::vector<uint8_t> one_longest(288, 0);
    one_longest[5] = 15;
    check_table_against_canonical(one_longest, 11);
  }
  SECTION("a code of every length 1-15: complete; one code fewer is incomplete, one more over-subscribed") {
    // Lengths 1, 2, ..., 15, 15: Kraft sum 1/2 + 1/4 + ... + 2^-15 + 2^-15 = 1.
    std::vector<uint8_t> lengths(288, 0);
    for (size_t s = 0; s < 15; ++s) lengths[s * 19] = static_cast<uint8_t>(s + 1);
    lengths[287] = 15;
    check_table_against_canonical(lengths, 11);
    std::vector<uint8_t> fewer = lengths;
    fewer[287] = 0;
    CHECK_THROWS_AS(build(fewer, 11), io::CodecError);
    std::vector<uint8_t> more = lengths;
    more[286] = 15;
    CHECK_THROWS_AS(build(more, 11), io::CodecError);
  }
  SECTION("over-subscribed at the first length: three 1-bit codes") {
    std::vector<uint8_t> three(32, 0);
    three[0] = three[1] = three[2] = 1;
    CHECK_THROWS_AS(build(three, 9), io::CodecError);
  }
}

// The pair entry of each 11-bit input against the canonical decoder: a pair
// exactly when the input starts with two literal codes (symbols < 256) whose
// lengths add up to at most 11 bits, which decode the same whatever bits follow.
void check_pairs_against_canonical(const std::vector<uint8_t>& lengths, size_t& pairs_seen) {
  std::vector<uint32_t> entries(lengths.size());
  for (size_t s = 0; s < entries.size(); ++s) {
    entries[s] = s < 256 ? he::make(he::kLiteral, static_cast<uint32_t>(s), 0)
                         : he::make(he::kLength, static_cast<uint32_t>(s), 0);
  }
  io::HuffmanDecodeTable table;
  io::build_huffman_decode_table(table, lengths.data(), static_cast<int>(lengths.size()), io::LiteralPairs::kPairBits,
                                 entries.data(), "test");
  io::LiteralPairs pairs;
  io::build_literal_pairs(table, pairs);
  const CanonicalCode canonical(lengths);
  constexpr uint32_t kBits = io::LiteralPairs::kPairBits;
  for (uint32_t bits = 0; bits < (1u << kBits); ++bits) {
    const auto [first, first_len] = canonical.decode_bit_by_bit(bits);  // the 4 bits above are 0: only an 11-bit prefix counts
    bool expect_pair = first >= 0 && first < 256 && first_len <= static_cast<int>(kBits);
    int second = -1, second_len = 0;
    if (expect_pair) {
      const auto decoded = canonical.decode_bit_by_bit(bits >> first_len);
      second = decoded.first;
      second_len = decoded.second;
      expect_pair = second >= 0 && second < 256 && first_len + second_len <= static_cast<int>(kBits);
    }
    const uint32_t e = pairs.entries[bits];
    CAPTURE(bits, first, first_len, second, second_len);
    REQUIRE(io::LiteralPairs::is_pair(e) == expect_pair);
    if (!expect_pair) continue;
    ++pairs_seen;
    REQUIRE(static_cast<int>(io::LiteralPairs::first(e)) == first);
    REQUIRE(static_cast<int>(io::LiteralPairs::second(e)) == second);
    REQUIRE(static_cast<int>(io::LiteralPairs::total_bits(e)) == first_len + second_len);
  }
}

TEST_CASE("literal pairs: every 11-bit input gives the two literals the bit-by-bit decoder reads") {
  std::mt19937_64 rng(1225);
  size_t pairs_seen = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const double ratio = 0.55 + 0.03 * trial;
    const std::vector<uint32_t> freq = skewed_frequencies(rng, 288, ratio);
    std::vector<uint8_t> lengths(288);
    io::huffman_code_lengths(freq.data(), 288, kMaxBits, lengths.data());
    CAPTURE(trial);
    check_pairs_against_canonical(lengths, pairs_seen);
  }
  // Deflate's fixed code (literals of 8 and 9 bits: no two fit 11 bits).
  std::vector<uint8_t> fixed(288);
  for (size_t s = 0; s < fixed.size(); ++s) {
    fixed[s] = static_cast<uint8_t>(io::deflate_format::fixed_literal_length_bits(static_cast<int>(s)));
  }
  size_t fixed_pairs = 0;
  check_pairs_against_canonical(fixed, fixed_pairs);
  CHECK(fixed_pairs == 0);
  CHECK(pairs_seen > 1000);  // the skewed codes' short literals pair up
}

TEST_CASE("inflate: literals with 12-15 bit codes, to the last byte of the output") {
  std::mt19937_64 rng(1206);
  // Byte b with probability ~ 0.6^b: the rare bytes get the longest codes.
  std::geometric_distribution<int> geometric(0.4);
  for (size_t size : {1u, 2u, 3u, 4u, 5u, 1000u, 65537u, 200003u}) {
    std::vector<uint8_t> data(size);
    for (uint8_t& b : data) b = static_cast<uint8_t>(std::min(255, geometric(rng)));
    std::vector<uint8_t> stream;
    io::deflate(data.data(), data.size(), stream);
    std::vector<uint8_t> out(size);
    const io::InflateResult r = io::inflate(stream.data(), stream.size(), out.data(), out.size());
    CAPTURE(size);
    CHECK(r.bytes_out == size);
    CHECK(r.bytes_in == stream.size());
    CHECK(out == data);
    // One byte short: the last literal has no room.
    if (size > 0) {
      std::vector<uint8_t> short_out(size - 1);
      CHECK_THROWS(io::inflate(stream.data(), stream.size(), short_out.data(), short_out.size()));
    }
  }
}

}  // namespace
}  // namespace artseg
