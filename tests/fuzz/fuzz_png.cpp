// libFuzzer target: the PNG reader (port/io/png_decode.hpp) on any bytes.
// Contract: a CodecError, or an image whose samples fill width x height x
// channels; a decoded greyscale or RGB image encodes (port/io/png_encode.hpp)
// and decodes back to the same samples. Each input is read once as it is and
// once with every chunk's CRC recomputed, so that mutations of the image data
// reach the inflate and filter code behind the CRC check.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "io/codec_error.hpp"
#include "io/crc32.hpp"
#include "io/png_decode.hpp"
#include "io/png_encode.hpp"

namespace {

using artseg::io::PngImage;

void check_round_trip(const PngImage& png) {
  const artseg::io::PngInfo& info = png.info;
  std::vector<uint8_t> file;
  if (info.bit_depth == 16 && info.colour_type == artseg::io::png_format::kGreyscale) {
    file = artseg::io::encode_png16(png.samples16.data(), info.width, info.height);
  } else if (info.bit_depth == 8 && info.colour_type == artseg::io::png_format::kGreyscale) {
    file = artseg::io::encode_png8(png.samples8.data(), info.width, info.height, 1);
  } else if (info.bit_depth == 8 && info.colour_type == artseg::io::png_format::kTruecolour) {
    file = artseg::io::encode_png8(png.samples8.data(), info.width, info.height, 3);
  } else {
    return;  // RGBA: the writer does not write alpha
  }
  const PngImage again = artseg::io::decode_png(file.data(), file.size());
  if (again.samples8 != png.samples8 || again.samples16 != png.samples16) std::abort();
}

uint32_t load_be32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 | static_cast<uint32_t>(p[2]) << 8 |
         static_cast<uint32_t>(p[3]);
}

// The input with each complete chunk's CRC rewritten to match.
std::vector<uint8_t> with_fixed_crcs(const uint8_t* data, size_t size) {
  std::vector<uint8_t> b(data, data + size);
  size_t at = 8;
  while (at + 12 <= b.size()) {
    const size_t length = load_be32(b.data() + at);
    if (length > b.size() - at - 12) break;
    const uint32_t crc = artseg::io::crc32(0, b.data() + at + 4, length + 4);
    for (size_t k = 0; k < 4; ++k) b[at + 8 + length + k] = static_cast<uint8_t>(crc >> (24 - 8 * k));
    at += 12 + length;
  }
  return b;
}

int check_one(const uint8_t* data, size_t size) {
  PngImage png;
  try {
    png = artseg::io::decode_png(data, size);
  } catch (const artseg::io::CodecError&) {
    return 0;  // refused with a reason
  }
  const size_t samples = size_t{png.info.width} * png.info.height * static_cast<size_t>(png.info.channels());
  const size_t got = png.info.bit_depth == 16 ? png.samples16.size() : png.samples8.size();
  if (got != samples) std::abort();
  // Small images only: the fuzzer's time goes to the reader, not to the writer.
  if (samples <= 4096) check_round_trip(png);
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  check_one(data, size);
  const std::vector<uint8_t> fixed = with_fixed_crcs(data, size);
  check_one(fixed.data(), fixed.size());
  return 0;
}
