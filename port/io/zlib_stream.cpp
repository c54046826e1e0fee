#include "io/zlib_stream.hpp"

#include <string>

#include "io/adler32.hpp"
#include "io/codec_error.hpp"
#include "io/deflate.hpp"
#include "io/inflate.hpp"

namespace artseg::io {
namespace {

constexpr uint32_t kMethodDeflate = 8;
constexpr uint32_t kMaxWindowLog2Minus8 = 7;  // CINFO: window 2^(CINFO + 8) <= 32 KiB
constexpr uint32_t kPresetDictionaryFlag = 0x20;
constexpr size_t kHeaderBytes = 2;
constexpr size_t kCheckBytes = 4;
// The header the encoder writes: 32 KiB window, deflate, "default" level, FCHECK set.
constexpr uint8_t kHeaderCmf = 0x78;
constexpr uint8_t kHeaderFlg = 0x9C;

}  // namespace

void zlib_decompress(const uint8_t* in, size_t in_size, uint8_t* out, size_t out_size) {
  if (in_size < kHeaderBytes + kCheckBytes) throw CodecError("zlib stream is truncated");
  const uint32_t cmf = in[0];
  const uint32_t flg = in[1];
  if ((cmf & 0x0Fu) != kMethodDeflate || (cmf >> 4) > kMaxWindowLog2Minus8) {
    throw CodecError("bad zlib header (not deflate with a window of at most 32 KiB)");
  }
  if ((cmf * 256 + flg) % 31 != 0) throw CodecError("bad zlib header (check bits)");
  if ((flg & kPresetDictionaryFlag) != 0) throw CodecError("bad zlib header (a preset dictionary)");
  const InflateResult r = inflate(in + kHeaderBytes, in_size - kHeaderBytes, out, out_size);
  if (r.bytes_out != out_size) {
    throw CodecError("image data too short: " + std::to_string(r.bytes_out) + " of " + std::to_string(out_size) +
                     " bytes");
  }
  const size_t check_at = kHeaderBytes + r.bytes_in;
  if (in_size - check_at < kCheckBytes) throw CodecError("zlib stream is truncated (no Adler-32)");
  const uint8_t* c = in + check_at;
  const uint32_t stored = static_cast<uint32_t>(c[0]) << 24 | static_cast<uint32_t>(c[1]) << 16 |
                          static_cast<uint32_t>(c[2]) << 8 | static_cast<uint32_t>(c[3]);
  if (adler32(1, out, out_size) != stored) throw CodecError("zlib Adler-32 mismatch");
}

std::vector<uint8_t> zlib_compress(const uint8_t* data, size_t size) {
  std::vector<uint8_t> stream{kHeaderCmf, kHeaderFlg};
  deflate(data, size, stream);
  const uint32_t check = adler32(1, data, size);
  for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<uint8_t>(check >> shift));
  return stream;
}

}  // namespace artseg::io
