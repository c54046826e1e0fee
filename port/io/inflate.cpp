#include "io/inflate.hpp"

#include <array>
#include <cstring>
#include <memory>

#include "io/byte_load.hpp"
#include "io/codec_error.hpp"
#include "io/huffman_decode_table.hpp"
#include "io/literal_pairs.hpp"

namespace artseg::io {
namespace {

namespace df = deflate_format;
namespace he = huffman_entry;

constexpr int kLiteralLengthPrimaryBits = 11;
static_assert(kLiteralLengthPrimaryBits == LiteralPairs::kPairBits,
              "build_literal_pairs reads the literal/length table's primary entries as 11-bit windows");
constexpr int kDistancePrimaryBits = 9;
constexpr int kCodeLengthPrimaryBits = df::kMaxCodeLengthCodeBits;
// A virtual zero byte beyond the end of the input may sit in the bit buffer
// (it is filled to at least 56 bits); once more than 8 are read, one has been used.
constexpr size_t kMaxVirtualBytes = 8;

struct SymbolEntries {
  std::array<uint32_t, df::kLiteralLengthSymbols> literal_length{};
  std::array<uint32_t, df::kDistanceSymbols> distance{};
  std::array<uint32_t, df::kCodeLengthSymbols> code_length{};
};

SymbolEntries make_symbol_entries() {
  SymbolEntries e;
  for (uint32_t s = 0; s < 256; ++s) e.literal_length[s] = he::make(he::kLiteral, s, 0);
  e.literal_length[df::kEndOfBlock] = he::make(he::kEndOfBlock, 0, 0);
  for (size_t k = 0; k < df::kLengthBase.size(); ++k) {
    e.literal_length[df::kFirstLengthSymbol + k] = he::make(he::kLength, df::kLengthBase[k], df::kLengthExtraBits[k]);
  }
  for (size_t s = df::kUsableLiteralLengthSymbols; s < df::kLiteralLengthSymbols; ++s) {
    e.literal_length[s] = he::make(he::kInvalid, 0, 0);
  }
  for (size_t k = 0; k < df::kDistanceBase.size(); ++k) {
    e.distance[k] = he::make(he::kDistance, df::kDistanceBase[k], df::kDistanceExtraBits[k]);
  }
  for (size_t s = df::kUsableDistanceSymbols; s < df::kDistanceSymbols; ++s) e.distance[s] = he::make(he::kInvalid, 0, 0);
  for (uint32_t s = 0; s < df::kCodeLengthSymbols; ++s) e.code_length[s] = he::make(he::kLiteral, s, 0);
  return e;
}

const SymbolEntries& symbol_entries() {
  static const SymbolEntries entries = make_symbol_entries();
  return entries;
}

struct FixedTables {
  HuffmanDecodeTable literal_length;
  HuffmanDecodeTable distance;
  LiteralPairs pairs;
};

FixedTables make_fixed_tables() {
  FixedTables t;
  std::array<uint8_t, df::kLiteralLengthSymbols> lengths{};
  for (int s = 0; s < df::kLiteralLengthSymbols; ++s) {
    lengths[static_cast<size_t>(s)] = static_cast<uint8_t>(df::fixed_literal_length_bits(s));
  }
  build_huffman_decode_table(t.literal_length, lengths.data(), df::kLiteralLengthSymbols, kLiteralLengthPrimaryBits,
                             symbol_entries().literal_length.data(), "fixed literal/length");
  lengths.fill(df::kFixedDistanceBits);
  build_huffman_decode_table(t.distance, lengths.data(), df::kDistanceSymbols, kDistancePrimaryBits,
                             symbol_entries().distance.data(), "fixed distance");
  build_literal_pairs(t.literal_length, t.pairs);
  return t;
}

const FixedTables& fixed_tables() {
  static const FixedTables tables = make_fixed_tables();
  return tables;
}

class Inflater {
 public:
  Inflater(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_capacity)
      : in_begin_(in), in_(in), in_end_(in + in_size), out_begin_(out), out_(out), out_end_(out + out_capacity) {}

  InflateResult run() {
    bool last = false;
    while (!last) {
      refill();
      last = take(1) != 0;
      const uint32_t type = static_cast<uint32_t>(take(2));
      if (type == df::kBlockStored) {
        stored_block();
      } else if (type == df::kBlockFixed) {
        huffman_block(fixed_tables().literal_length, fixed_tables().pairs, fixed_tables().distance);
      } else if (type == df::kBlockDynamic) {
        read_dynamic_tables();
        huffman_block(literal_length_storage_, literal_pairs_storage_, distance_storage_);
      } else {
        throw CodecError("invalid deflate block type 3");
      }
    }
    // Whole bytes left in the bit buffer were read ahead, not used.
    const size_t unused_bytes = static_cast<size_t>(bit_count_ / 8);
    const size_t read = static_cast<size_t>(in_ - in_begin_) + virtual_bytes_;
    if (unused_bytes < virtual_bytes_) throw CodecError("deflate stream is truncated");
    return InflateResult{static_cast<size_t>(out_ - out_begin_), read - unused_bytes};
  }

 private:
  // Fills the bit buffer to at least 56 bits.
  void refill() {
    if (in_end_ - in_ >= 8) {
      bits_ |= load_le64(in_) << bit_count_;
      in_ += (63 - bit_count_) >> 3;
      bit_count_ |= 56;
      return;
    }
    while (bit_count_ <= 56) {
      if (in_ < in_end_) {
        bits_ |= static_cast<uint64_t>(*in_++) << bit_count_;
      } else if (++virtual_bytes_ > kMaxVirtualBytes) {
        throw CodecError("deflate stream is truncated");
      }
      bit_count_ += 8;
    }
  }

  uint64_t take(unsigned n) {
    const uint64_t v = bits_ & ((uint64_t{1} << n) - 1);
    bits_ >>= n;
    bit_count_ -= n;
    return v;
  }

  // The next entry of `table` (the bit buffer holds >= 15 bits), consumed.
  uint32_t decode(const HuffmanDecodeTable& table) {
    uint32_t e = table.primary[static_cast<size_t>(bits_ & ((uint64_t{1} << table.primary_bits) - 1))];
    if (he::kind(e) == he::kLong) e = decode_long_code(table, e, bits_);
    take(he::code_bits(e));
    return e;
  }

  void stored_block() {
    // Back to a byte boundary; the whole bytes still in the bit buffer are the next input bytes.
    take(bit_count_ % 8);
    const size_t buffered = static_cast<size_t>(bit_count_ / 8);
    if (buffered < virtual_bytes_) throw CodecError("deflate stream is truncated");
    in_ -= buffered - virtual_bytes_;
    virtual_bytes_ = 0;
    bits_ = 0;
    bit_count_ = 0;
    if (in_end_ - in_ < 4) throw CodecError("deflate stream is truncated (stored block header)");
    const size_t len = static_cast<size_t>(in_[0] | in_[1] << 8);
    const size_t nlen = static_cast<size_t>(in_[2] | in_[3] << 8);
    in_ += 4;
    if ((len ^ nlen) != 0xFFFFu) throw CodecError("stored deflate block: LEN and NLEN disagree");
    if (static_cast<size_t>(in_end_ - in_) < len) throw CodecError("deflate stream is truncated (stored block)");
    if (static_cast<size_t>(out_end_ - out_) < len) throw CodecError("deflate stream holds more data than expected");
    if (len > 0) std::memcpy(out_, in_, len);
    in_ += len;
    out_ += len;
  }

  void read_dynamic_tables() {
    const int literal_lengths = static_cast<int>(take(5)) + 257;
    const int distances = static_cast<int>(take(5)) + 1;
    const int code_lengths = static_cast<int>(take(4)) + 4;
    if (literal_lengths > df::kUsableLiteralLengthSymbols || distances > df::kUsableDistanceSymbols) {
      throw CodecError("dynamic deflate block lists too many literal/length or distance codes");
    }
    std::array<uint8_t, df::kCodeLengthSymbols> cl_lengths{};
    for (int k = 0; k < code_lengths; ++k) {
      refill();
      cl_lengths[df::kCodeLengthOrder[static_cast<size_t>(k)]] = static_cast<uint8_t>(take(3));
    }
    build_huffman_decode_table(code_length_, cl_lengths.data(), df::kCodeLengthSymbols, kCodeLengthPrimaryBits,
                               symbol_entries().code_length.data(), "code-length");
    std::array<uint8_t, df::kUsableLiteralLengthSymbols + df::kUsableDistanceSymbols> lengths{};
    const int total = literal_lengths + distances;
    int n = 0;
    while (n < total) {
      refill();
      const uint32_t e = decode(code_length_);
      if (he::kind(e) == he::kInvalid) throw CodecError("invalid code-length code in a dynamic deflate block");
      const uint32_t symbol = he::value(e);
      if (symbol < 16) {
        lengths[static_cast<size_t>(n++)] = static_cast<uint8_t>(symbol);
        continue;
      }
      uint8_t repeated = 0;
      int times = 0;
      if (symbol == 16) {
        if (n == 0) throw CodecError("dynamic deflate block repeats a code length before the first");
        repeated = lengths[static_cast<size_t>(n - 1)];
        times = 3 + static_cast<int>(take(2));
      } else if (symbol == 17) {
        times = 3 + static_cast<int>(take(3));
      } else {
        times = 11 + static_cast<int>(take(7));
      }
      if (n + times > total) throw CodecError("dynamic deflate block: code lengths run past the table");
      for (int k = 0; k < times; ++k) lengths[static_cast<size_t>(n++)] = repeated;
    }
    if (lengths[df::kEndOfBlock] == 0) throw CodecError("dynamic deflate block has no end-of-block code");
    build_huffman_decode_table(literal_length_storage_, lengths.data(), literal_lengths, kLiteralLengthPrimaryBits,
                               symbol_entries().literal_length.data(), "literal/length");
    build_huffman_decode_table(distance_storage_, lengths.data() + literal_lengths, distances, kDistancePrimaryBits,
                               symbol_entries().distance.data(), "distance");
    build_literal_pairs(literal_length_storage_, literal_pairs_storage_);
  }

  // Appends `length` bytes from `distance` back; returns the new end of the output.
  static uint8_t* copy_match(const uint8_t* out_begin, uint8_t* out, const uint8_t* out_end, size_t length,
                             size_t distance) {
    if (distance > static_cast<size_t>(out - out_begin)) {
      throw CodecError("deflate distance too far back (before the start of the data)");
    }
    const size_t room = static_cast<size_t>(out_end - out);
    if (length > room) throw CodecError("deflate stream holds more data than expected");
    uint8_t* dst = out;
    const uint8_t* src = out - distance;
    uint8_t* const end = out + length;
    if (distance >= 8 && room >= length + 8) {
      // 8 bytes at a time (up to 7 past the match, rewritten later): the source
      // is always at least 8 bytes behind, so every chunk reads finished bytes.
      do {
        std::memcpy(dst, src, 8);
        dst += 8;
        src += 8;
      } while (dst < end);
    } else if (distance == 1) {
      std::memset(dst, *src, length);
    } else {
      for (size_t k = 0; k < length; ++k) dst[k] = src[k];
    }
    return end;
  }

  // The hot loop works on local copies of the bit buffer and the pointers: a
  // store through the uint8_t output may alias any member, locals it cannot.
  // Depth images are nearly all literals (a 512x424 frame: ~400,000 literals,
  // ~6,000 matches): a refill serves up to four literal pairs (literal_pairs.hpp)
  // or, where the next codes are no pair, up to three single literals.
  void huffman_block(const HuffmanDecodeTable& literal_length, const LiteralPairs& literal_pairs,
                     const HuffmanDecodeTable& distance) {
    const uint32_t* const pair_table = literal_pairs.entries.data();
    const uint64_t pair_mask = (uint64_t{1} << LiteralPairs::kPairBits) - 1;
    const uint32_t* const lit_table = literal_length.primary.data();
    const uint32_t* const dist_table = distance.primary.data();
    const uint64_t lit_mask = (uint64_t{1} << literal_length.primary_bits) - 1;
    const uint64_t dist_mask = (uint64_t{1} << distance.primary_bits) - 1;
    const uint8_t* const in_end = in_end_;
    uint8_t* const out_begin = out_begin_;
    uint8_t* const out_end = out_end_;
    uint64_t bits = bits_;
    unsigned count = bit_count_;
    const uint8_t* in = in_;
    uint8_t* out = out_;
    // Fills the bit buffer to >= 56 bits (any count below 64 may be refilled).
    const auto refill_local = [&] {
      if (in_end - in >= 8) {
        bits |= load_le64(in) << count;
        in += (63 - count) >> 3;
        count |= 56;
      } else {
        bits_ = bits, bit_count_ = count, in_ = in;
        refill();
        bits = bits_, count = bit_count_, in = in_;
      }
    };
    // The next literal/length entry, consumed (the buffer holds >= 15 bits).
    const auto next_literal_length = [&] {
      uint32_t e = lit_table[bits & lit_mask];
      if (he::kind(e) == he::kLong) e = decode_long_code(literal_length, e, bits);
      bits >>= he::code_bits(e);
      count -= he::code_bits(e);
      return e;
    };
    // The longest codes are 15 bits: after a refill to 56 bits, three codes fit;
    // a pair takes at most 11 bits, so four pairs fit.
    constexpr int kLiteralsPerRefill = 3;
    constexpr int kPairsPerRefill = 4;
    for (;;) {
      refill_local();
      uint32_t pair = pair_table[bits & pair_mask];
      if (LiteralPairs::is_pair(pair) && out_end - out >= 2 * kPairsPerRefill) {
        int pairs = 0;
        do {
          out[0] = static_cast<uint8_t>(LiteralPairs::first(pair));
          out[1] = static_cast<uint8_t>(LiteralPairs::second(pair));
          out += 2;
          bits >>= LiteralPairs::total_bits(pair);
          count -= LiteralPairs::total_bits(pair);
          pair = pair_table[bits & pair_mask];
        } while (++pairs < kPairsPerRefill && LiteralPairs::is_pair(pair));
        continue;
      }
      uint32_t e = next_literal_length();
      if (he::kind(e) == he::kLiteral) {
        if (out_end - out < kLiteralsPerRefill) {
          if (out == out_end) throw CodecError("deflate stream holds more data than expected");
          *out++ = static_cast<uint8_t>(he::value(e));
          continue;
        }
        *out++ = static_cast<uint8_t>(he::value(e));
        e = next_literal_length();  // >= 41 bits were left
        if (he::kind(e) == he::kLiteral) {
          *out++ = static_cast<uint8_t>(he::value(e));
          e = next_literal_length();  // >= 26 bits were left
          if (he::kind(e) == he::kLiteral) {
            *out++ = static_cast<uint8_t>(he::value(e));
            continue;
          }
        }
      }
      if (he::kind(e) != he::kLength) {
        if (he::kind(e) == he::kEndOfBlock) break;
        throw CodecError("invalid literal/length code in deflate data");
      }
      // The length's extra bits, the distance code and its extra bits: <= 5 + 15 + 13.
      constexpr unsigned kMatchTailBits = 33;
      if (count < kMatchTailBits) refill_local();
      const unsigned length_extra = he::extra_bits(e);
      const size_t length = he::value(e) + static_cast<size_t>(bits & ((uint64_t{1} << length_extra) - 1));
      bits >>= length_extra;
      count -= length_extra;
      uint32_t d = dist_table[bits & dist_mask];
      if (he::kind(d) == he::kLong) d = decode_long_code(distance, d, bits);
      bits >>= he::code_bits(d);
      count -= he::code_bits(d);
      if (he::kind(d) != he::kDistance) throw CodecError("invalid distance code in deflate data");
      const unsigned distance_extra = he::extra_bits(d);
      const size_t dist = he::value(d) + static_cast<size_t>(bits & ((uint64_t{1} << distance_extra) - 1));
      bits >>= distance_extra;
      count -= distance_extra;
      out = copy_match(out_begin, out, out_end, length, dist);
    }
    bits_ = bits, bit_count_ = count, in_ = in, out_ = out;
  }

  const uint8_t* in_begin_;
  const uint8_t* in_;
  const uint8_t* in_end_;
  uint8_t* out_begin_;
  uint8_t* out_;
  uint8_t* out_end_;
  uint64_t bits_ = 0;
  unsigned bit_count_ = 0;
  size_t virtual_bytes_ = 0;
  HuffmanDecodeTable code_length_;
  HuffmanDecodeTable literal_length_storage_;
  HuffmanDecodeTable distance_storage_;
  LiteralPairs literal_pairs_storage_;
};

}  // namespace

InflateResult inflate(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_capacity) {
  // On the heap: its tables are ~86 KB, too much for the stack of a
  // robot's worker thread (one allocation per stream).
  const auto inflater = std::make_unique<Inflater>(in, in_size, out, out_capacity);
  return inflater->run();
}

}  // namespace artseg::io
