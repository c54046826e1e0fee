// A DEFLATE encoder (RFC 1951): LZ77 with lazy matching (lz77_matcher.hpp),
// then per block of symbols the cheapest of a stored, fixed-Huffman or
// dynamic-Huffman block (optimal length-limited codes, huffman_code_lengths.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace artseg::io {

// Appends the raw DEFLATE stream of data[0, size) to `out`.
void deflate(const uint8_t* data, size_t size, std::vector<uint8_t>& out);

}  // namespace artseg::io
