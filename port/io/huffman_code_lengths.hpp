// Optimal length-limited Huffman code lengths (the package-merge algorithm of
// Larmore and Hirschberg, 1990), for deflate's dynamic blocks.
#pragma once

#include <cstdint>

namespace artseg::io {

// lengths[s] for the `symbols` symbols of frequency freq[s]: 0 for a symbol of
// frequency 0, otherwise at most max_bits, minimising sum freq[s] * lengths[s].
// With two or more used symbols the code is complete (Kraft sum exactly 1);
// a single used symbol gets length 1. Requires 2^max_bits >= used symbols.
void huffman_code_lengths(const uint32_t* freq, int symbols, int max_bits, uint8_t* lengths);

}  // namespace artseg::io
