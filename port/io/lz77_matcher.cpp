#include "io/lz77_matcher.hpp"

#include <algorithm>

#include "io/byte_load.hpp"
#include "io/deflate_format.hpp"

namespace artseg::io {
namespace {

namespace df = deflate_format;
constexpr size_t kWindow = static_cast<size_t>(df::kWindowSize);
constexpr size_t kWindowMask = kWindow - 1;
constexpr size_t kMinMatch = static_cast<size_t>(df::kMinMatch);
constexpr size_t kMaxMatch = static_cast<size_t>(df::kMaxMatch);
// A 3-byte match further back than this costs about as many bits as its three
// literals (a distance code with 10+ extra bits): it is not taken.
constexpr size_t kMaxShortMatchDistance = 4096;

uint32_t hash3(const uint8_t* p, int bits) {
  const uint32_t v = static_cast<uint32_t>(p[0]) << 16 | static_cast<uint32_t>(p[1]) << 8 | p[2];
  return (v * 2654435761u) >> (32 - bits);  // Knuth's multiplicative hash
}

constexpr int kMinHashBits = 8;

int hash_bits_for(size_t size) {
  int bits = kMinHashBits;
  while (bits < Lz77Matcher::kMaxHashBits && (size_t{1} << bits) < size) ++bits;
  return bits;
}

// The number of equal leading bytes of a and b, at most `limit`.
size_t common_length(const uint8_t* a, const uint8_t* b, size_t limit) {
  size_t n = 0;
  while (n + 8 <= limit) {
    const uint64_t x = load_le64(a + n) ^ load_le64(b + n);
    if (x != 0) return n + static_cast<size_t>(__builtin_ctzll(x) / 8);
    n += 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

}  // namespace

Lz77Matcher::Lz77Matcher(const uint8_t* data, size_t size, Lz77Tables& tables)
    : data_(data), size_(size), hash_bits_(hash_bits_for(size)), head_(tables.head), prev_(tables.prev) {
  head_.assign(size_t{1} << hash_bits_, -1);
  prev_.assign(std::min(kWindow, std::max<size_t>(size, 1)), -1);
}

void Lz77Matcher::insert(size_t pos) {
  if (pos + kMinMatch > size_) return;
  const uint32_t h = hash3(data_ + pos, hash_bits_);
  prev_[pos & kWindowMask] = head_[h];
  head_[h] = static_cast<int32_t>(pos);
}

Lz77Match Lz77Matcher::find(size_t pos) const {
  Lz77Match best;
  if (pos + kMinMatch > size_) return best;
  const size_t limit = std::min(kMaxMatch, size_ - pos);
  const uint8_t* here = data_ + pos;
  int32_t candidate = head_[hash3(here, hash_bits_)];
  for (int chain = 0; chain < kMaxChain && candidate >= 0; ++chain) {
    const size_t c = static_cast<size_t>(candidate);
    if (c >= pos || pos - c > kWindow) break;
    const uint8_t* there = data_ + c;
    // Only a candidate that beats the best so far at its last byte is worth comparing.
    if (there[best.length] == here[best.length] || best.length == 0) {
      const size_t len = common_length(here, there, limit);
      if (len > best.length && len >= kMinMatch && (len > kMinMatch || pos - c <= kMaxShortMatchDistance)) {
        best.length = len;
        best.distance = pos - c;
        if (len >= kNiceLength || len == limit) break;
      }
    }
    const int32_t next = prev_[c & kWindowMask];
    if (next >= candidate) break;  // the slot was reused by a newer position: the chain ends
    candidate = next;
  }
  return best;
}

}  // namespace artseg::io
