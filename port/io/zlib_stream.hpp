// The zlib wrapper around DEFLATE data (RFC 1950): a 2-byte header (method 8,
// window <= 32 KiB, no preset dictionary) and the Adler-32 of the data at the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace artseg::io {

// Decodes the zlib stream in[0, in_size) into exactly out_size bytes at out.
// CodecError if the header is bad, the DEFLATE data is malformed or decodes to
// more or fewer bytes than out_size, or the Adler-32 does not match.
void zlib_decompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size);

// A zlib stream of data[0, size) (deflate.hpp's encoder).
std::vector<uint8_t> zlib_compress(const uint8_t* data, size_t size);

}  // namespace artseg::io
