#include "io/deflate.hpp"

#include <algorithm>
#include <array>

#include "io/deflate_format.hpp"
#include "io/huffman_code_lengths.hpp"
#include "io/lz77_matcher.hpp"

namespace artseg::io {
namespace {

namespace df = deflate_format;

constexpr size_t kSymbolsPerBlock = 16384;
constexpr size_t kLazyLimit = 32;
constexpr size_t kMaxInsertedMatch = 64;  // longer matches insert only their last kMinMatchTail positions
constexpr size_t kMinMatchTail = 3;  // a match at least this long is taken without looking one byte further
constexpr size_t kLitLen = df::kLiteralLengthSymbols;
constexpr size_t kDist = df::kDistanceSymbols;
constexpr size_t kCodeLen = df::kCodeLengthSymbols;

// Symbol and extra bits of each match length and distance.
struct SymbolTables {
  std::array<uint8_t, df::kMaxMatch + 1> length_code{};        // index into kLengthBase
  std::array<uint8_t, df::kWindowSize + 1> distance_code{};    // index into kDistanceBase
};

SymbolTables make_symbol_tables() {
  SymbolTables t;
  for (size_t k = 0; k < df::kLengthBase.size(); ++k) {
    const size_t end = k + 1 < df::kLengthBase.size() ? df::kLengthBase[k + 1] : df::kMaxMatch + 1;
    for (size_t len = df::kLengthBase[k]; len < end; ++len) t.length_code[len] = static_cast<uint8_t>(k);
  }
  // Length 258 has its own symbol (285), not 284 + 31.
  t.length_code[df::kMaxMatch] = static_cast<uint8_t>(df::kLengthBase.size() - 1);
  for (size_t k = 0; k < df::kDistanceBase.size(); ++k) {
    const size_t end = k + 1 < df::kDistanceBase.size() ? df::kDistanceBase[k + 1] : df::kWindowSize + 1;
    for (size_t d = df::kDistanceBase[k]; d < end; ++d) t.distance_code[d] = static_cast<uint8_t>(k);
  }
  return t;
}

const SymbolTables& symbol_tables() {
  static const SymbolTables tables = make_symbol_tables();
  return tables;
}

// One LZ77 output: a literal (distance 0) or a match.
struct Symbol {
  uint16_t length_or_literal;
  uint16_t distance;
};

class BitWriter {
 public:
  explicit BitWriter(std::vector<uint8_t>& out) : out_(out) {}
  // The low n bits of v (n <= 32), first bit lowest.
  void put(uint32_t v, unsigned n) {
    acc_ |= static_cast<uint64_t>(v) << count_;
    count_ += n;
    while (count_ >= 8) {
      out_.push_back(static_cast<uint8_t>(acc_));
      acc_ >>= 8;
      count_ -= 8;
    }
  }
  void align() {
    if (count_ > 0) put(0, 8 - count_);
  }
  unsigned pending_bits() const { return count_; }

 private:
  std::vector<uint8_t>& out_;
  uint64_t acc_ = 0;
  unsigned count_ = 0;
};

// A canonical Huffman code: codes (bit-reversed, ready for BitWriter) from lengths.
template <size_t N>
struct Code {
  std::array<uint8_t, N> lengths{};
  std::array<uint16_t, N> codes{};

  void assign_codes() {
    std::array<uint16_t, df::kMaxCodeBits + 2> next{};
    std::array<uint16_t, df::kMaxCodeBits + 1> count{};
    for (uint8_t len : lengths) ++count[len];
    count[0] = 0;
    uint32_t code = 0;
    for (size_t len = 1; len <= df::kMaxCodeBits; ++len) {
      code = (code + count[len - 1]) << 1;
      next[len] = static_cast<uint16_t>(code);
    }
    for (size_t s = 0; s < N; ++s) {
      const unsigned len = lengths[s];
      if (len == 0) continue;
      uint32_t c = next[len]++;
      uint32_t r = 0;
      for (unsigned k = 0; k < len; ++k) {
        r = r << 1 | (c & 1u);
        c >>= 1;
      }
      codes[s] = static_cast<uint16_t>(r);
    }
  }
  void put(BitWriter& w, size_t symbol) const { w.put(codes[symbol], lengths[symbol]); }
};

// Code lengths from frequencies, with at least two used symbols (a complete code
// that every inflate accepts).
template <size_t N>
void lengths_from(const std::array<uint32_t, N>& freq, int symbols, int max_bits, Code<N>& code) {
  std::array<uint32_t, N> f = freq;
  int used = 0;
  for (int s = 0; s < symbols; ++s) used += f[static_cast<size_t>(s)] > 0 ? 1 : 0;
  for (size_t s = 0; used < 2; ++s) {
    if (f[s] == 0) {
      f[s] = 1;
      ++used;
    }
  }
  huffman_code_lengths(f.data(), symbols, max_bits, code.lengths.data());
  code.assign_codes();
}

// A run-length coded entry of the code-length sequence (symbols 0..18, section 3.2.7).
struct LengthRun {
  uint8_t symbol;
  uint8_t extra;
};

std::vector<LengthRun> run_length_code(const std::vector<uint8_t>& lengths) {
  std::vector<LengthRun> runs;
  size_t i = 0;
  while (i < lengths.size()) {
    const uint8_t len = lengths[i];
    size_t run = 1;
    while (i + run < lengths.size() && lengths[i + run] == len) ++run;
    size_t left = run;
    if (len == 0) {
      while (left >= 11) {
        const size_t n = std::min<size_t>(left, 138);
        runs.push_back(LengthRun{18, static_cast<uint8_t>(n - 11)});
        left -= n;
      }
      if (left >= 3) {
        runs.push_back(LengthRun{17, static_cast<uint8_t>(left - 3)});
        left = 0;
      }
    } else {
      runs.push_back(LengthRun{len, 0});
      --left;
      while (left >= 3) {
        const size_t n = std::min<size_t>(left, 6);
        runs.push_back(LengthRun{16, static_cast<uint8_t>(n - 3)});
        left -= n;
      }
    }
    for (; left > 0; --left) runs.push_back(LengthRun{len, 0});
    i += run;
  }
  return runs;
}

unsigned run_extra_bits(uint8_t symbol) { return symbol == 16 ? 2 : symbol == 17 ? 3 : symbol == 18 ? 7 : 0; }

class BlockWriter {
 public:
  BlockWriter(const uint8_t* data, std::vector<uint8_t>& out) : data_(data), writer_(out) {
    for (size_t s = 0; s < kLitLen; ++s) fixed_lit_.lengths[s] = static_cast<uint8_t>(df::fixed_literal_length_bits(static_cast<int>(s)));
    fixed_lit_.assign_codes();
    fixed_dist_.lengths.fill(df::kFixedDistanceBits);
    fixed_dist_.assign_codes();
    symbols_.reserve(kSymbolsPerBlock);
  }

  void literal(size_t pos) {
    const uint8_t byte = data_[pos];
    symbols_.push_back(Symbol{byte, 0});
    ++lit_freq_[byte];
  }
  void match(size_t length, size_t distance) {
    const SymbolTables& t = symbol_tables();
    symbols_.push_back(Symbol{static_cast<uint16_t>(length), static_cast<uint16_t>(distance)});
    ++lit_freq_[df::kFirstLengthSymbol + t.length_code[length]];
    ++dist_freq_[t.distance_code[distance]];
  }
  bool full() const { return symbols_.size() >= kSymbolsPerBlock; }

  // Writes the symbols since the last flush, which cover data[block_start_, end),
  // as the cheapest of: a stored block, the LZ77 symbols with the fixed or with a
  // dynamic code, or the bytes as literals alone with a dynamic code (noisy data,
  // such as a colour image's filtered rows, codes smaller without short matches).
  void flush(size_t end, bool final_block) {
    lit_freq_[df::kEndOfBlock] = 1;
    Code<kLitLen> lit;
    Code<kDist> dist;
    lengths_from(lit_freq_, df::kUsableLiteralLengthSymbols, df::kMaxCodeBits, lit);
    lengths_from(dist_freq_, df::kUsableDistanceSymbols, df::kMaxCodeBits, dist);
    const DynamicHeader header = dynamic_header(lit, dist);

    std::array<uint32_t, kLitLen> byte_freq{};
    for (size_t k = block_start_; k < end; ++k) ++byte_freq[data_[k]];
    byte_freq[df::kEndOfBlock] = 1;
    const std::array<uint32_t, kDist> no_distances{};
    Code<kLitLen> bytes_lit;
    Code<kDist> bytes_dist;
    lengths_from(byte_freq, df::kUsableLiteralLengthSymbols, df::kMaxCodeBits, bytes_lit);
    lengths_from(no_distances, df::kUsableDistanceSymbols, df::kMaxCodeBits, bytes_dist);
    const DynamicHeader bytes_header = dynamic_header(bytes_lit, bytes_dist);

    const size_t stored_bytes = end - block_start_;
    const uint64_t extra = extra_bits();
    const uint64_t fixed_bits = 3 + payload_bits(lit_freq_, dist_freq_, fixed_lit_, fixed_dist_) + extra;
    const uint64_t dynamic_bits = 3 + header.bits + payload_bits(lit_freq_, dist_freq_, lit, dist) + extra;
    const uint64_t bytes_bits = 3 + bytes_header.bits + payload_bits(byte_freq, no_distances, bytes_lit, bytes_dist);
    // Stored: to the byte boundary, then LEN/NLEN and the bytes, per 65535-byte block.
    const uint64_t stored_blocks = std::max<uint64_t>(1, (stored_bytes + df::kMaxStoredBlock - 1) / df::kMaxStoredBlock);
    const uint64_t stored_bits = stored_blocks * (3 + 7 + 32) + 8 * static_cast<uint64_t>(stored_bytes);

    const uint64_t best = std::min({stored_bits, fixed_bits, dynamic_bits, bytes_bits});
    if (best == stored_bits) {
      write_stored(end, final_block);
    } else if (best == fixed_bits) {
      write_block_header(final_block, df::kBlockFixed);
      write_symbols(fixed_lit_, fixed_dist_);
    } else if (best == dynamic_bits) {
      write_block_header(final_block, df::kBlockDynamic);
      write_dynamic_header(header);
      write_symbols(lit, dist);
    } else {
      write_block_header(final_block, df::kBlockDynamic);
      write_dynamic_header(bytes_header);
      for (size_t k = block_start_; k < end; ++k) bytes_lit.put(writer_, data_[k]);
      bytes_lit.put(writer_, df::kEndOfBlock);
    }
    if (final_block) writer_.align();
    symbols_.clear();
    lit_freq_.fill(0);
    dist_freq_.fill(0);
    block_start_ = end;
  }

 private:
  struct DynamicHeader {
    std::vector<uint8_t> all_lengths;  // HLIT literal/length lengths, then HDIST distance lengths
    size_t literal_lengths = 0;
    size_t distances = 0;
    std::vector<LengthRun> runs;
    Code<kCodeLen> code_length;
    size_t code_length_count = 0;  // HCLEN + 4
    uint64_t bits = 0;
  };

  DynamicHeader dynamic_header(const Code<kLitLen>& lit, const Code<kDist>& dist) const {
    DynamicHeader h;
    h.literal_lengths = df::kUsableLiteralLengthSymbols;
    while (h.literal_lengths > static_cast<size_t>(df::kFirstLengthSymbol) && lit.lengths[h.literal_lengths - 1] == 0) {
      --h.literal_lengths;
    }
    h.distances = df::kUsableDistanceSymbols;
    while (h.distances > 1 && dist.lengths[h.distances - 1] == 0) --h.distances;
    h.all_lengths.assign(lit.lengths.begin(), lit.lengths.begin() + static_cast<std::ptrdiff_t>(h.literal_lengths));
    h.all_lengths.insert(h.all_lengths.end(), dist.lengths.begin(),
                         dist.lengths.begin() + static_cast<std::ptrdiff_t>(h.distances));
    h.runs = run_length_code(h.all_lengths);
    std::array<uint32_t, kCodeLen> freq{};
    for (const LengthRun& r : h.runs) ++freq[r.symbol];
    lengths_from(freq, df::kCodeLengthSymbols, df::kMaxCodeLengthCodeBits, h.code_length);
    h.code_length_count = df::kCodeLengthSymbols;
    while (h.code_length_count > 4 && h.code_length.lengths[df::kCodeLengthOrder[h.code_length_count - 1]] == 0) {
      --h.code_length_count;
    }
    h.bits = 5 + 5 + 4 + 3 * h.code_length_count;
    for (const LengthRun& r : h.runs) h.bits += h.code_length.lengths[r.symbol] + run_extra_bits(r.symbol);
    return h;
  }

  void write_dynamic_header(const DynamicHeader& h) {
    writer_.put(static_cast<uint32_t>(h.literal_lengths - 257), 5);
    writer_.put(static_cast<uint32_t>(h.distances - 1), 5);
    writer_.put(static_cast<uint32_t>(h.code_length_count - 4), 4);
    for (size_t k = 0; k < h.code_length_count; ++k) writer_.put(h.code_length.lengths[df::kCodeLengthOrder[k]], 3);
    for (const LengthRun& r : h.runs) {
      h.code_length.put(writer_, r.symbol);
      if (run_extra_bits(r.symbol) > 0) writer_.put(r.extra, run_extra_bits(r.symbol));
    }
  }

  uint64_t extra_bits() const {
    uint64_t bits = 0;
    for (size_t k = 0; k < df::kLengthExtraBits.size(); ++k) {
      bits += static_cast<uint64_t>(lit_freq_[df::kFirstLengthSymbol + k]) * df::kLengthExtraBits[k];
    }
    for (size_t k = 0; k < df::kDistanceExtraBits.size(); ++k) {
      bits += static_cast<uint64_t>(dist_freq_[k]) * df::kDistanceExtraBits[k];
    }
    return bits;
  }

  // The bits of the symbols' codes (without extra bits).
  static uint64_t payload_bits(const std::array<uint32_t, kLitLen>& lit_freq, const std::array<uint32_t, kDist>& dist_freq,
                               const Code<kLitLen>& lit, const Code<kDist>& dist) {
    uint64_t bits = 0;
    for (size_t s = 0; s < kLitLen; ++s) bits += static_cast<uint64_t>(lit_freq[s]) * lit.lengths[s];
    for (size_t s = 0; s < kDist; ++s) bits += static_cast<uint64_t>(dist_freq[s]) * dist.lengths[s];
    return bits;
  }

  void write_block_header(bool final_block, uint32_t type) {
    writer_.put(final_block ? 1u : 0u, 1);
    writer_.put(type, 2);
  }

  void write_symbols(const Code<kLitLen>& lit, const Code<kDist>& dist) {
    const SymbolTables& t = symbol_tables();
    for (const Symbol& s : symbols_) {
      if (s.distance == 0) {
        lit.put(writer_, s.length_or_literal);
        continue;
      }
      const size_t lc = t.length_code[s.length_or_literal];
      lit.put(writer_, df::kFirstLengthSymbol + lc);
      if (df::kLengthExtraBits[lc] > 0) writer_.put(s.length_or_literal - df::kLengthBase[lc], df::kLengthExtraBits[lc]);
      const size_t dc = t.distance_code[s.distance];
      dist.put(writer_, dc);
      if (df::kDistanceExtraBits[dc] > 0) writer_.put(s.distance - df::kDistanceBase[dc], df::kDistanceExtraBits[dc]);
    }
    lit.put(writer_, df::kEndOfBlock);
  }

  void write_stored(size_t end, bool final_block) {
    size_t pos = block_start_;
    do {
      const size_t n = std::min<size_t>(end - pos, df::kMaxStoredBlock);
      const bool last = final_block && pos + n == end;
      writer_.put(last ? 1u : 0u, 1);
      writer_.put(df::kBlockStored, 2);
      writer_.align();
      writer_.put(static_cast<uint32_t>(n), 16);
      writer_.put(static_cast<uint32_t>(n) ^ 0xFFFFu, 16);
      for (size_t k = 0; k < n; ++k) writer_.put(data_[pos + k], 8);
      pos += n;
    } while (pos < end);
  }

  const uint8_t* data_;
  BitWriter writer_;
  Code<kLitLen> fixed_lit_;
  Code<kDist> fixed_dist_;
  std::vector<Symbol> symbols_;
  std::array<uint32_t, kLitLen> lit_freq_{};
  std::array<uint32_t, kDist> dist_freq_{};
  size_t block_start_ = 0;
};

}  // namespace

void deflate(const uint8_t* data, size_t size, std::vector<uint8_t>& out) {
  // The hash chains are kept per thread: images of one size follow each other.
  thread_local Lz77Tables tables;
  out.reserve(out.size() + size / 8 + 64);
  BlockWriter blocks(data, out);
  Lz77Matcher matcher(data, size, tables);
  size_t pos = 0;
  bool have_match = false;  // `match` was found at `pos` already (the lazy step)
  Lz77Match match;
  while (pos < size) {
    if (!have_match) match = matcher.find(pos);
    matcher.insert(pos);
    have_match = false;
    if (match.length == 0) {
      blocks.literal(pos++);
    } else {
      // Lazy matching: a longer match one byte on is worth a literal first.
      Lz77Match next;
      if (match.length < kLazyLimit && pos + 1 < size) next = matcher.find(pos + 1);
      if (next.length > match.length) {
        blocks.literal(pos++);
        match = next;
        have_match = true;
      } else {
        blocks.match(match.length, match.distance);
        // The positions inside a long match (a run in a mask) are not worth the
        // hashing: later matches find the run through its start and its last bytes.
        const size_t first = match.length > kMaxInsertedMatch ? match.length - kMinMatchTail : 1;
        for (size_t k = first; k < match.length; ++k) matcher.insert(pos + k);
        pos += match.length;
      }
    }
    if (blocks.full()) blocks.flush(pos, false);
  }
  blocks.flush(pos, true);
}

}  // namespace artseg::io
