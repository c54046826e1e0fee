// Bad PNGs and bad DEFLATE data: each is a CodecError (IoError naming the file
// through png_image), never a crash, an overflow or a huge allocation.
#include <catch2/catch.hpp>

#include <random>

#include "io/codec_error.hpp"
#include "io/inflate.hpp"
#include "io/png_decode.hpp"
#include "io/png_image.hpp"
#include "io/atomic_file.hpp"
#include "port_test_support.hpp"
#include "png_test_support.hpp"

namespace artseg {
namespace {

using Catch::Matchers::Contains;
using test::Bytes;
namespace pf = io::png_format;

std::string decode_error(const Bytes& file) {
  try {
    io::decode_png(file.data(), file.size());
  } catch (const io::CodecError& e) {
    return e.what();
  }
  FAIL("expected a CodecError, the PNG decoded");
  return "";
}

std::string inflate_error(const Bytes& stream, size_t capacity) {
  Bytes out(capacity);
  try {
    io::inflate(stream.data(), stream.size(), out.data(), out.size());
  } catch (const io::CodecError& e) {
    return e.what();
  }
  FAIL("expected a CodecError, the stream inflated");
  return "";
}

Bytes small_png(uint32_t w = 13, uint32_t h = 11) {
  std::mt19937_64 rng(520);
  const Bytes rows = test::structured_bytes(rng, size_t{w} * h * 2);
  return test::png_with_filters(rows, w, h, 16, pf::kGreyscale, {0, 1, 2, 3, 4}, 97);
}

// The PNG of a 1x1 8-bit greyscale image whose image data is this zlib stream.
Bytes png_around(const Bytes& zlib, uint32_t w = 1, uint32_t h = 1) {
  return test::png_file(test::ihdr(w, h, 8, pf::kGreyscale), zlib);
}

constexpr size_t kFirstIdatAt = 8 + 25;

TEST_CASE("corrupt PNG: every truncation is an error") {
  const Bytes file = small_png();
  REQUIRE(io::decode_png(file.data(), file.size()).samples16.size() == 13u * 11u);
  for (size_t n = 0; n < file.size(); ++n) {
    CAPTURE(n);
    CHECK_THROWS_AS(io::decode_png(file.data(), n), io::CodecError);
  }
}

TEST_CASE("corrupt PNG: a changed byte anywhere is caught by a CRC, or the signature check") {
  const Bytes file = small_png();
  for (size_t at = 0; at < file.size(); ++at) {
    Bytes bad = file;
    bad[at] ^= 0x10;
    CAPTURE(at);
    CHECK_THROWS_AS(io::decode_png(bad.data(), bad.size()), io::CodecError);
  }
  Bytes bad = file;
  bad[kFirstIdatAt + 8] ^= 1;  // IDAT data
  CHECK_THAT(decode_error(bad), Contains("IDAT fails its CRC"));
}

TEST_CASE("corrupt PNG: bad zlib headers and check value") {
  const Bytes good = io::zlib_compress(Bytes{7}.data(), 0);
  SECTION("method other than deflate") {
    CHECK_THAT(decode_error(png_around({0x77, 0x01, 0, 0, 0, 0, 0})), Contains("bad zlib header"));
  }
  SECTION("a window above 32 KiB") {
    CHECK_THAT(decode_error(png_around({0x88, 0x01, 0, 0, 0, 0, 0})), Contains("bad zlib header"));
  }
  SECTION("check bits") { CHECK_THAT(decode_error(png_around({0x78, 0x02, 0, 0, 0, 0, 0})), Contains("check bits")); }
  SECTION("a preset dictionary") {
    CHECK_THAT(decode_error(png_around({0x78, 0xBB, 0, 0, 0, 0, 0})), Contains("preset dictionary"));
  }
  SECTION("Adler-32 mismatch") {
    const Bytes raw{0, 200};  // filter 0, one pixel
    Bytes z = io::zlib_compress(raw.data(), raw.size());
    z.back() ^= 1;
    CHECK_THAT(decode_error(png_around(z)), Contains("Adler-32"));
  }
  SECTION("no Adler-32 at all") {
    const Bytes raw{0, 200};
    Bytes z = io::zlib_compress(raw.data(), raw.size());
    z.resize(z.size() - 4);
    CHECK_THAT(decode_error(png_around(z)), Contains("truncated"));
  }
  CHECK(good.size() > 2);
}

TEST_CASE("corrupt PNG: IHDR sizes and kinds out of bounds") {
  const Bytes tiny_zlib = io::zlib_compress(Bytes{0, 0}.data(), 2);
  CHECK_THAT(decode_error(test::png_file(test::ihdr(0, 5, 8, 0), tiny_zlib)), Contains("zero width"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(70000, 1, 8, 0), tiny_zlib)), Contains("beyond the reader's bound"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(0xFFFFFFFFu, 0xFFFFFFFFu, 16, 6), tiny_zlib)),
             Contains("beyond the reader's bound"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(60000, 60000, 8, 0), tiny_zlib)), Contains("beyond the reader's bound"));
  // Allowed size, but the image data could never inflate to it: refused before allocating.
  CHECK_THAT(decode_error(test::png_file(test::ihdr(65536, 1024, 16, 0), tiny_zlib)), Contains("too short"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(5, 5, 3, 0), tiny_zlib)), Contains("does not allow"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(5, 5, 8, 5), tiny_zlib)), Contains("does not allow"));
  CHECK_THAT(decode_error(test::png_file(test::ihdr(5, 5, 16, 3), tiny_zlib)), Contains("does not allow"));
  Bytes odd = test::ihdr(5, 5, 8, 0);
  odd[10] = 1;  // compression method 1
  CHECK_THAT(decode_error(test::png_file(odd, tiny_zlib)), Contains("unknown compression"));
  Bytes long_ihdr = test::ihdr(5, 5, 8, 0);
  long_ihdr.push_back(0);
  CHECK_THAT(decode_error(test::png_file(long_ihdr, tiny_zlib)), Contains("not 13"));
}

TEST_CASE("corrupt PNG: chunk structure") {
  const Bytes file = small_png();
  SECTION("no IEND") {
    const Bytes cut(file.begin(), file.end() - 12);
    CHECK_THAT(decode_error(cut), Contains("before its IEND"));
  }
  SECTION("IHDR not first") {
    Bytes b(pf::kSignature.begin(), pf::kSignature.end());
    test::put_chunk(b, "tEXt", {'a', 0, 'b'});
    b.insert(b.end(), file.begin() + 8, file.end());
    CHECK_THAT(decode_error(b), Contains("does not start with an IHDR"));
  }
  SECTION("no IDAT") {
    Bytes b(file.begin(), file.begin() + kFirstIdatAt);
    test::put_chunk(b, "IEND", {});
    CHECK_THAT(decode_error(b), Contains("no IDAT"));
  }
  SECTION("IDAT chunks apart") {
    Bytes b(file.begin(), file.begin() + kFirstIdatAt);
    const uint32_t first_len = static_cast<uint32_t>(file[kFirstIdatAt + 3] | file[kFirstIdatAt + 2] << 8);
    const size_t second = kFirstIdatAt + 12 + first_len;
    b.insert(b.end(), file.begin() + kFirstIdatAt, file.begin() + static_cast<std::ptrdiff_t>(second));
    test::put_chunk(b, "tEXt", {'a', 0, 'b'});
    b.insert(b.end(), file.begin() + static_cast<std::ptrdiff_t>(second), file.end());
    CHECK_THAT(decode_error(b), Contains("not consecutive"));
  }
  SECTION("an unknown critical chunk") {
    Bytes b(file.begin(), file.begin() + kFirstIdatAt);
    test::put_chunk(b, "ABCD", {1});
    b.insert(b.end(), file.begin() + kFirstIdatAt, file.end());
    CHECK_THAT(decode_error(b), Contains("unknown critical chunk ABCD"));
  }
  SECTION("a chunk length above 2^31 - 1") {
    Bytes b = file;
    b[kFirstIdatAt] = 0x80;
    CHECK_THAT(decode_error(b), Contains("above 2^31"));
  }
  SECTION("a chunk running past the end") {
    Bytes b = file;
    b[kFirstIdatAt + 1] = 0x7F;
    CHECK_THAT(decode_error(b), Contains("runs past the end"));
  }
}

TEST_CASE("corrupt PNG: image data of the wrong length, a bad filter type") {
  SECTION("too short") {
    const Bytes raw{0, 1, 2};  // 3 of the 1 + 4 bytes of a 4x1 row
    CHECK_THAT(decode_error(png_around(io::zlib_compress(raw.data(), raw.size()), 4, 1)), Contains("too short"));
  }
  SECTION("too long") {
    const Bytes raw{0, 1, 2, 3, 4, 5, 6};
    CHECK_THAT(decode_error(png_around(io::zlib_compress(raw.data(), raw.size()), 4, 1)), Contains("more data"));
  }
  SECTION("filter type 5") {
    const Bytes raw{5, 1};
    CHECK_THAT(decode_error(png_around(io::zlib_compress(raw.data(), raw.size()))), Contains("filter type 5"));
  }
}

TEST_CASE("corrupt DEFLATE: block types, stored lengths, Huffman codes, distances") {
  SECTION("block type 3") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(3, 2);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("block type 3"));
  }
  SECTION("stored LEN and NLEN disagree") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(0, 2);
    w.put(0, 5);
    w.put(3, 16);
    w.put(0x1234, 16);
    w.put(0, 24);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("LEN and NLEN"));
  }
  SECTION("stored block past the end of the input") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(0, 2);
    w.put(0, 5);
    w.put(50, 16);
    w.put(50 ^ 0xFFFF, 16);
    w.put(0, 16);
    CHECK_THAT(inflate_error(w.bytes(), 100), Contains("truncated"));
  }
  SECTION("distance too far back (a match before any output)") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(1, 2);
    w.put_code(257 - 256, 7);  // length 3
    w.put_code(0, 5);          // distance 1
    w.put_code(0, 7);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("too far back"));
  }
  SECTION("distance one beyond the output") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(1, 2);
    w.put_code(0x30 + 'a', 8);
    w.put_code(0x30 + 'b', 8);
    w.put_code(257 - 256, 7);  // length 3
    w.put_code(2, 5);          // distance 3: one before the start
    w.put_code(0, 7);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("too far back"));
  }
  SECTION("fixed-code symbols 286/287 and distance codes 30/31") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(1, 2);
    w.put_code(0xC0 + (286 - 280), 8);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("invalid literal/length code"));
    test::TestBitWriter d;
    d.put(1, 1);
    d.put(1, 2);
    d.put_code(0x30 + 'a', 8);
    d.put_code(257 - 256, 7);
    d.put_code(30, 5);
    CHECK_THAT(inflate_error(d.bytes(), 10), Contains("invalid distance code"));
  }
  SECTION("an over-subscribed code-length code") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(2, 2);
    w.put(0, 5);
    w.put(0, 5);
    w.put(0, 4);                          // 4 code-length code lengths (16, 17, 18, 0)
    for (int k = 0; k < 4; ++k) w.put(1, 3);  // four 1-bit codes
    w.put(0, 32);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("over-subscribed code-length"));
  }
  SECTION("an incomplete literal/length code") {
    // Code-length code: 1 -> 1 bit ("0"), 18 -> 1 bit ("1"). Lengths: 18 x 138 zeros... the
    // literal/length alphabet gets lengths of 1 for symbols 0 and 1 and 256 is 0: no end code.
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(2, 2);
    w.put(0, 5);   // 257 literal/length lengths
    w.put(0, 5);   // 1 distance length
    w.put(14, 4);  // 18 code-length lengths
    const int order[18] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1};
    for (int s : order) w.put((s == 18 || s == 1) ? 1u : 0u, 3);
    // Canonical: 1 -> "0", 18 -> "1". Literal 0: length 1, then 255 zeros (18: 138 + 117), symbol 256: 1,
    // distance: 1. Only "1"s for 0 and 256: but make symbol 5 length 1 too: three 1-bit codes.
    w.put_code(0, 1);  // symbol 0: 1
    w.put_code(0, 1);  // symbol 1: 1
    w.put_code(0, 1);  // symbol 2: 1  -> over-subscribed literal/length code
    w.put_code(1, 1);
    w.put(138 - 11, 7);
    w.put_code(1, 1);
    w.put(115 - 11, 7);  // symbols 3..255 are 0 (138 + 115 = 253)
    w.put_code(0, 1);    // 256: 1
    w.put_code(0, 1);    // distance 0: 1
    w.put(0, 16);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("Huffman code"));
  }
  SECTION("a code length repeated before the first") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(2, 2);
    w.put(0, 5);
    w.put(0, 5);
    w.put(0, 4);
    // 16, 17, 18, 0 each 2 bits: a complete code. Canonical: 0 -> 00, 16 -> 01, 17 -> 10, 18 -> 11.
    for (int k = 0; k < 4; ++k) w.put(2, 3);
    w.put_code(1, 2);  // 16 first
    w.put(0, 16);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("before the first"));
  }
  SECTION("no end-of-block code") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(2, 2);
    w.put(0, 5);
    w.put(0, 5);
    w.put(0, 4);
    for (int k = 0; k < 4; ++k) w.put(2, 3);  // 0 -> 00, 16 -> 01, 17 -> 10, 18 -> 11
    w.put_code(3, 2);
    w.put(138 - 11, 7);
    w.put_code(3, 2);
    w.put(120 - 11, 7);  // 258 zeros: every literal/length and the distance
    w.put(0, 16);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("no end-of-block"));
  }
  SECTION("truncated fixed block") {
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(1, 2);
    for (int k = 0; k < 4; ++k) w.put_code(0x30 + 'a', 8);
    CHECK_THAT(inflate_error(w.bytes(), 10), Contains("truncated"));
  }
}

TEST_CASE("unsupported PNG kinds: a clear IoError naming the file") {
  test::ScratchDir dir("png-kinds");
  const Bytes raw8{0, 1, 2, 3, 4};
  SECTION("interlaced") {
    const Bytes file = test::png_file(test::ihdr(4, 1, 16, pf::kGreyscale, 1), io::zlib_compress(raw8.data(), 5));
    io::write_file_atomic(dir / "i.png", file.data(), file.size());
    CHECK_THAT(test::io_error_of([&] { io::read_depth_png(dir / "i.png"); }),
               Contains("i.png") && Contains("interlaced"));
    CHECK_THAT(decode_error(file), Contains("not supported"));
  }
  SECTION("palette") {
    const Bytes file = test::png_file(test::ihdr(4, 1, 8, pf::kIndexed), io::zlib_compress(raw8.data(), 5));
    io::write_file_atomic(dir / "p.png", file.data(), file.size());
    CHECK_THAT(test::io_error_of([&] { io::read_mask_png(dir / "p.png"); }),
               Contains("p.png") && Contains("palette") && Contains("must be 8-bit with 1 channel"));
    CHECK_THAT(decode_error(file), Contains("not supported"));
  }
  SECTION("1-bit greyscale") {
    const Bytes file = test::png_file(test::ihdr(4, 1, 1, pf::kGreyscale), io::zlib_compress(raw8.data(), 2));
    io::write_file_atomic(dir / "b.png", file.data(), file.size());
    CHECK_THAT(test::io_error_of([&] { io::read_mask_png(dir / "b.png"); }),
               Contains("b.png") && Contains("1-bit with 1 channel"));
  }
  SECTION("16-bit RGB as colour") {
    const Bytes file = test::png_file(test::ihdr(1, 1, 16, pf::kTruecolour), io::zlib_compress(raw8.data(), 5));
    io::write_file_atomic(dir / "c.png", file.data(), file.size());
    CHECK_THAT(test::io_error_of([&] { io::read_color_png(dir / "c.png"); }),
               Contains("c.png") && Contains("16-bit with 3 channels"));
  }
  SECTION("corrupt data through png_image") {
    Bytes file = small_png();
    file[kFirstIdatAt + 8] ^= 1;
    io::write_file_atomic(dir / "x.png", file.data(), file.size());
    CHECK_THAT(test::io_error_of([&] { io::read_depth_png(dir / "x.png"); }),
               Contains("x.png") && Contains("truncated or corrupted") && Contains("CRC"));
  }
}

}  // namespace
}  // namespace artseg
