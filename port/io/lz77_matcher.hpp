// The LZ77 half of deflate: the longest earlier match of the bytes at a
// position, within deflate's 32 KiB window, from hash chains of 3-byte prefixes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace artseg::io {

struct Lz77Match {
  size_t length = 0;    // 0, or kMinMatch..kMaxMatch
  size_t distance = 0;  // 1..kWindowSize
};

// The hash chains' storage, which a caller may keep from one input to the next
// (no fresh pages to fault in per image).
struct Lz77Tables {
  std::vector<int32_t> head;  // newest position of each hash, or -1
  std::vector<int32_t> prev;  // the previous position of the same hash, by position mod window
};

class Lz77Matcher {
 public:
  // data[0, size) stays alive and unchanged, and `tables` is not used by another
  // matcher, while this one is used.
  Lz77Matcher(const uint8_t* data, size_t size, Lz77Tables& tables);

  // The longest match (of at least deflate's minimum length) of data[pos..]
  // against positions inserted so far, following at most kMaxChain links.
  Lz77Match find(size_t pos) const;
  // Makes data[pos..pos+3) findable; positions are inserted in increasing order
  // (not necessarily all of them).
  void insert(size_t pos);

  static constexpr int kMaxHashBits = 15;  // smaller inputs get a smaller table (fewer pages to clear)
  static constexpr int kMaxChain = 8;       // candidates compared per search
  static constexpr size_t kNiceLength = 128;  // a match this long ends the search

 private:
  const uint8_t* data_;
  size_t size_;
  int hash_bits_;
  std::vector<int32_t>& head_;
  std::vector<int32_t>& prev_;
};

}  // namespace artseg::io
