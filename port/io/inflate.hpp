// A DEFLATE decoder (RFC 1951): stored, fixed-Huffman and dynamic-Huffman
// blocks, table-driven (huffman_decode_table.hpp) with a 64-bit bit buffer.
#pragma once

#include <cstddef>
#include <cstdint>

namespace artseg::io {

struct InflateResult {
  size_t bytes_out = 0;  // bytes written to the output
  size_t bytes_in = 0;   // bytes of the input the stream took, through its last block
};

// Decodes the raw DEFLATE stream at the start of in[0, in_size) into
// out[0, out_capacity). CodecError if the stream is truncated, malformed (bad
// block type, bad Huffman code lengths, an invalid code, a distance beyond the
// start of the output) or decodes to more than out_capacity bytes.
InflateResult inflate(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_capacity);

}  // namespace artseg::io
