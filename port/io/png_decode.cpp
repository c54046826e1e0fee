#include "io/png_decode.hpp"

#include <cstring>
#include <memory>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "io/codec_error.hpp"
#include "io/crc32.hpp"
#include "io/deflate_format.hpp"
#include "io/png_filter.hpp"
#include "io/zlib_stream.hpp"

namespace artseg::io {
namespace {

namespace pf = png_format;

uint32_t load_be32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 | static_cast<uint32_t>(p[2]) << 8 |
         static_cast<uint32_t>(p[3]);
}

std::string chunk_name(uint32_t type) {
  std::string name;
  for (int shift = 24; shift >= 0; shift -= 8) {
    const char c = static_cast<char>((type >> shift) & 0xFFu);
    name += (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ? c : '?';
  }
  return name;
}

struct Chunk {
  uint32_t type = 0;
  const uint8_t* data = nullptr;
  size_t length = 0;
};

// Walks the chunks after the signature, checking each one's bounds and CRC.
class ChunkReader {
 public:
  ChunkReader(const uint8_t* file, size_t size) : file_(file), size_(size), pos_(pf::kSignature.size()) {}

  Chunk next() {
    if (size_ - pos_ < pf::kChunkOverhead) throw CodecError("PNG file ends before its IEND chunk");
    const uint8_t* p = file_ + pos_;
    const uint32_t length = load_be32(p);
    Chunk c;
    c.type = load_be32(p + 4);
    if (length > pf::kMaxChunkLength) throw CodecError("PNG chunk " + chunk_name(c.type) + " has a length above 2^31 - 1");
    if (size_ - pos_ - pf::kChunkOverhead < length) {
      throw CodecError("PNG chunk " + chunk_name(c.type) + " runs past the end of the file");
    }
    c.data = p + 8;
    c.length = length;
    if (crc32(0, p + 4, length + 4) != load_be32(p + 8 + length)) {
      throw CodecError("PNG chunk " + chunk_name(c.type) + " fails its CRC");
    }
    pos_ += pf::kChunkOverhead + length;
    return c;
  }

 private:
  const uint8_t* file_;
  size_t size_;
  size_t pos_;
};

bool allowed_bit_depth(int colour_type, int bit_depth) {
  switch (colour_type) {
    case pf::kGreyscale: return bit_depth == 1 || bit_depth == 2 || bit_depth == 4 || bit_depth == 8 || bit_depth == 16;
    case pf::kIndexed: return bit_depth == 1 || bit_depth == 2 || bit_depth == 4 || bit_depth == 8;
    case pf::kTruecolour:
    case pf::kGreyscaleAlpha:
    case pf::kTruecolourAlpha: return bit_depth == 8 || bit_depth == 16;
    default: return false;
  }
}

PngInfo parse_ihdr(const Chunk& c) {
  if (c.type != pf::kIhdr) throw CodecError("PNG does not start with an IHDR chunk");
  if (c.length != pf::kIhdrLength) throw CodecError("PNG IHDR chunk has length " + std::to_string(c.length) + ", not 13");
  PngInfo info;
  info.width = load_be32(c.data);
  info.height = load_be32(c.data + 4);
  info.bit_depth = c.data[8];
  info.colour_type = c.data[9];
  const int compression = c.data[10], filter = c.data[11], interlace = c.data[12];
  if (info.width == 0 || info.height == 0) throw CodecError("PNG IHDR states a zero width or height");
  if (info.width > pf::kMaxDimension || info.height > pf::kMaxDimension ||
      uint64_t{info.width} * info.height > pf::kMaxPixels) {
    throw CodecError("PNG image is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
                     ", beyond the reader's bound (" + std::to_string(pf::kMaxDimension) + " a side, " +
                     std::to_string(pf::kMaxPixels) + " pixels)");
  }
  if (!allowed_bit_depth(info.colour_type, info.bit_depth)) {
    throw CodecError("PNG IHDR states colour type " + std::to_string(info.colour_type) + " with bit depth " +
                     std::to_string(info.bit_depth) + ", which the PNG specification does not allow");
  }
  if (compression != 0 || filter != 0) throw CodecError("PNG IHDR states an unknown compression or filter method");
  if (interlace > 1) throw CodecError("PNG IHDR states an unknown interlace method");
  info.interlaced = interlace == 1;
  return info;
}

void check_signature(const uint8_t* file, size_t size) {
  if (size < pf::kSignature.size() || std::memcmp(file, pf::kSignature.data(), pf::kSignature.size()) != 0) {
    throw CodecError("not a PNG file (bad signature)");
  }
}

// Buffers kept from one decode to the next on a thread (a recording decodes many
// images of one size): no allocation and no fresh pages per image. A buffer
// above kMaxKeptBytes is released after its image.
constexpr size_t kMaxKeptBytes = size_t{8} << 20;

struct Scratch {
  std::vector<uint8_t> compressed;
  std::unique_ptr<uint8_t[]> raw;  // not zero-filled: inflate writes every byte it keeps
  size_t raw_capacity = 0;

  uint8_t* raw_of(size_t size) {
    if (size > raw_capacity) {
      raw.reset(new uint8_t[size]);
      raw_capacity = size;
    }
    return raw.get();
  }
  void release_large() {
    if (raw_capacity > kMaxKeptBytes) {
      raw.reset();
      raw_capacity = 0;
    }
    if (compressed.capacity() > kMaxKeptBytes) std::vector<uint8_t>().swap(compressed);
  }
};

thread_local Scratch t_scratch;

// The concatenated data of the IDAT chunks (which must be consecutive), through IEND.
void read_image_data(ChunkReader& chunks, std::vector<uint8_t>& data) {
  data.clear();
  bool seen_idat = false, idat_ended = false;
  for (;;) {
    const Chunk c = chunks.next();
    if (c.type == pf::kIend) break;
    if (c.type == pf::kIdat) {
      if (idat_ended) throw CodecError("PNG IDAT chunks are not consecutive");
      seen_idat = true;
      data.insert(data.end(), c.data, c.data + c.length);
      continue;
    }
    if (seen_idat) idat_ended = true;
    if (c.type == pf::kIhdr) throw CodecError("PNG has a second IHDR chunk");
    // PLTE may accompany truecolour as a suggestion; other unknown critical chunks cannot be skipped.
    if (pf::is_critical(c.type) && c.type != pf::kPlte) {
      throw CodecError("PNG has an unknown critical chunk " + chunk_name(c.type));
    }
  }
  if (!seen_idat) throw CodecError("PNG has no IDAT (image data) chunk");
}

// Unfilters the rows of raw (each a filter type byte and row_bytes bytes) and
// stores their samples in `image`.
void unfilter_into(const PngInfo& info, uint8_t* raw, PngImage& image) {
  const size_t row_bytes = info.row_bytes();
  const size_t stride = row_bytes + 1;
  const size_t bpp = info.bytes_per_pixel();
  const std::vector<uint8_t> zeros(row_bytes, 0);
  const uint8_t* prior = zeros.data();
  for (size_t v = 0; v < info.height; ++v) {
    uint8_t* row = raw + v * stride;
    unfilter_row(row[0], row + 1, prior, row_bytes, bpp);
    prior = row + 1;
  }
  const size_t samples_per_row = static_cast<size_t>(info.width) * static_cast<size_t>(info.channels());
  if (info.bit_depth == 16) {
    image.samples16.resize(samples_per_row * info.height);
    uint16_t* out = image.samples16.data();
    for (size_t v = 0; v < info.height; ++v) {
      const uint8_t* row = raw + v * stride + 1;
      size_t i = 0;
#if defined(__SSE2__)
      // Eight big-endian samples at a time: each 16-bit lane's two bytes swapped.
      for (; i + 8 <= samples_per_row; i += 8) {
        const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + 2 * i));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_or_si128(_mm_slli_epi16(x, 8), _mm_srli_epi16(x, 8)));
      }
#endif
      for (; i < samples_per_row; ++i) out[i] = static_cast<uint16_t>(row[2 * i] << 8 | row[2 * i + 1]);
      out += samples_per_row;
    }
  } else {
    image.samples8.resize(samples_per_row * info.height);
    for (size_t v = 0; v < info.height; ++v) {
      std::memcpy(image.samples8.data() + v * samples_per_row, raw + v * stride + 1, samples_per_row);
    }
  }
}

}  // namespace

PngInfo read_png_info(const uint8_t* file, size_t size) {
  check_signature(file, size);
  ChunkReader chunks(file, size);
  return parse_ihdr(chunks.next());
}

PngImage decode_png(const uint8_t* file, size_t size) {
  check_signature(file, size);
  ChunkReader chunks(file, size);
  PngImage image;
  image.info = parse_ihdr(chunks.next());
  const PngInfo& info = image.info;
  if (!info.supported()) throw CodecError("PNG kind not supported");
  Scratch& scratch = t_scratch;
  std::vector<uint8_t>& compressed = scratch.compressed;
  read_image_data(chunks, compressed);

  const uint64_t raw_size = uint64_t{info.row_bytes() + 1} * info.height;  // a filter type byte per row
  if (raw_size > pf::kMaxInflateRatio * compressed.size() + deflate_format::kMaxMatch) {
    throw CodecError("PNG image data (" + std::to_string(compressed.size()) + " bytes) is too short for a " +
                     std::to_string(info.width) + "x" + std::to_string(info.height) + " image");
  }
  uint8_t* raw = scratch.raw_of(static_cast<size_t>(raw_size));
  try {
    zlib_decompress(compressed.data(), compressed.size(), raw, static_cast<size_t>(raw_size));
    unfilter_into(info, raw, image);
  } catch (...) {
    scratch.release_large();
    throw;
  }
  scratch.release_large();
  return image;
}

}  // namespace artseg::io
