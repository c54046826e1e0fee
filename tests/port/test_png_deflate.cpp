// inflate / deflate: our encoder's streams decode to the input (through our
// decoder and through OpenCV's zlib), zlib's streams of every level and
// strategy decode with ours, and hand-made blocks of each type.
#include <catch2/catch.hpp>

#include <cmath>
#include <queue>
#include <random>

#include "io/codec_error.hpp"
#include "io/deflate.hpp"
#include "io/huffman_code_lengths.hpp"
#include "io/inflate.hpp"
#include "io/png_decode.hpp"
#include "io/zlib_stream.hpp"
#include "png_test_support.hpp"

namespace artseg {
namespace {

using test::Bytes;

Bytes inflate_all(const Bytes& stream, size_t size) {
  Bytes out(size);
  const io::InflateResult r = io::inflate(stream.data(), stream.size(), out.data(), out.size());
  REQUIRE(r.bytes_out == size);
  CHECK(r.bytes_in == stream.size());
  return out;
}

std::vector<Bytes> sample_inputs() {
  std::mt19937_64 rng(502);
  std::vector<Bytes> inputs;
  inputs.push_back({});
  inputs.push_back({42});
  inputs.push_back(Bytes(100000, 0));  // one long run: matches at distance 1
  inputs.push_back(test::structured_bytes(rng, 1000));
  inputs.push_back(test::structured_bytes(rng, 300000));  // several blocks
  Bytes noise(70000);  // incompressible: stored blocks (more than one: 65535 bytes each)
  test::UniformInt<int> byte(0, 255);
  for (uint8_t& b : noise) b = static_cast<uint8_t>(byte(rng));
  inputs.push_back(noise);
  Bytes text;
  const std::string line = "the moving part of the drawer, seen from the camera, ";
  while (text.size() < 50000) text.insert(text.end(), line.begin(), line.end());
  inputs.push_back(text);
  return inputs;
}

TEST_CASE("deflate then inflate gives back the input") {
  for (const Bytes& input : sample_inputs()) {
    Bytes stream;
    io::deflate(input.data(), input.size(), stream);
    CAPTURE(input.size(), stream.size());
    CHECK(inflate_all(stream, input.size()) == input);
    // zlib framing too.
    const Bytes z = io::zlib_compress(input.data(), input.size());
    Bytes out(input.size());
    io::zlib_decompress(z.data(), z.size(), out.data(), out.size());
    CHECK(out == input);
  }
}

TEST_CASE("deflate compresses runs and repeats, and never grows data much") {
  const std::vector<Bytes> inputs = sample_inputs();
  Bytes run_stream, noise_stream, text_stream;
  io::deflate(inputs[2].data(), inputs[2].size(), run_stream);
  io::deflate(inputs[5].data(), inputs[5].size(), noise_stream);
  io::deflate(inputs[6].data(), inputs[6].size(), text_stream);
  CHECK(run_stream.size() < 200);                        // 100000 zeros
  // Stored: 5 bytes per block (one block per 16384 symbols, here 16384 bytes).
  CHECK(noise_stream.size() <= inputs[5].size() + 5 * (inputs[5].size() / 16384 + 2));
  CHECK(text_stream.size() < inputs[6].size() / 50);
}

TEST_CASE("inflate reads zlib's streams of every level and strategy (OpenCV's PNG writer)") {
  std::mt19937_64 rng(503);
  const Bytes pixels = test::structured_bytes(rng, 97 * 61);
  const cv::Mat image(61, 97, CV_8UC1, const_cast<uint8_t*>(pixels.data()));
  for (int level = 0; level <= 9; ++level) {
    for (int strategy : {cv::IMWRITE_PNG_STRATEGY_DEFAULT, cv::IMWRITE_PNG_STRATEGY_FILTERED,
                         cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY, cv::IMWRITE_PNG_STRATEGY_RLE,
                         cv::IMWRITE_PNG_STRATEGY_FIXED}) {
      std::vector<uint8_t> file;
      REQUIRE(cv::imencode(".png", image, file,
                           {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy}));
      CAPTURE(level, strategy);
      const io::PngImage png = io::decode_png(file.data(), file.size());
      CHECK(png.samples8 == pixels);
    }
  }
}

TEST_CASE("inflate: hand-made stored, fixed and dynamic blocks") {
  SECTION("a stored block then a fixed block with overlapping matches") {
    test::TestBitWriter w;
    w.put(0, 1);  // not final
    w.put(0, 2);  // stored
    w.put(0, 5);  // to the byte boundary
    w.put(3, 16);
    w.put(0xFFFC, 16);
    for (uint32_t b : {0x61u, 0x62u, 0x63u}) w.put(b, 8);  // "abc"
    w.put(1, 1);  // final
    w.put(1, 2);  // fixed
    // Literal 'd' (0x64): 8-bit code 0x30 + 0x64.
    w.put_code(0x30 + 'd', 8);
    // Length 10 (symbol 264, 7-bit code 264 - 256 = 8), distance 4 (symbol 3, 5 bits, no extra):
    // "abcd" repeated over itself.
    w.put_code(264 - 256, 7);
    w.put_code(3, 5);
    // Length 3 (symbol 257), distance 1 (symbol 0).
    w.put_code(257 - 256, 7);
    w.put_code(0, 5);
    w.put_code(0, 7);  // end of block (256)
    const std::string expected = "abcdabcdabcdabbbb";
    CHECK(inflate_all(w.bytes(), expected.size()) == Bytes(expected.begin(), expected.end()));
  }
  SECTION("a dynamic block with a single-code distance alphabet") {
    // HLIT 257 (literals 0..255 + end), HDIST 1, HCLEN 18 (up to code length 8 in the order).
    test::TestBitWriter w;
    w.put(1, 1);
    w.put(2, 2);
    w.put(0, 5);
    w.put(0, 5);
    w.put(14, 4);  // 18 code-length code lengths
    // Code-length code: symbols 8 and 0 and 1 get 2-bit codes, 18 a 2-bit code: complete (4 codes).
    // Order: 16 17 18 0 8 7 9 6 10 5 11 4 12 3 13 2 14 1.
    const int order[18] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1};
    for (int s : order) w.put((s == 8 || s == 0 || s == 1 || s == 18) ? 2u : 0u, 3);
    // Canonical 2-bit codes in symbol order: 0 -> 00, 1 -> 01, 8 -> 10, 18 -> 11.
    // Literal/length lengths: 'x' (120) and end-of-block (256) 1 bit each, the rest 0.
    w.put_code(3, 2);
    w.put(120 - 11, 7);  // 18: 120 zeros (symbols 0..119)
    w.put_code(1, 2);    // 'x' -> length 1
    w.put_code(3, 2);
    w.put(135 - 11, 7);  // 18: 135 zeros (121..255)
    w.put_code(1, 2);    // end of block (256) -> length 1
    w.put_code(1, 2);    // the one distance code -> length 1
    // Canonical: 'x' -> 0, end -> 1.
    for (int k = 0; k < 5; ++k) w.put_code(0, 1);
    w.put_code(1, 1);
    CHECK(inflate_all(w.bytes(), 5) == Bytes(5, 'x'));
  }
}

// The optimal (unlimited) Huffman code from the textbook merge of the two
// lightest: its cost and the depth of its tree.
struct HuffmanOracle {
  uint64_t cost = 0;
  int depth = 0;
};
HuffmanOracle huffman_oracle(const std::vector<uint32_t>& freq) {
  using Node = std::pair<uint64_t, int>;  // weight, depth below
  std::priority_queue<Node, std::vector<Node>, std::greater<>> q;
  for (uint32_t f : freq) {
    if (f > 0) q.push({f, 0});
  }
  HuffmanOracle r;
  while (q.size() > 1) {
    const Node a = q.top();
    q.pop();
    const Node b = q.top();
    q.pop();
    r.cost += a.first + b.first;
    q.push({a.first + b.first, std::max(a.second, b.second) + 1});
  }
  r.depth = q.top().second;
  return r;
}

TEST_CASE("package-merge: optimal, complete, within the length limit") {
  std::mt19937_64 rng(504);
  test::UniformInt<int> count(2, 286), freq(0, 5000);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<uint32_t> f(static_cast<size_t>(count(rng)));
    for (uint32_t& x : f) x = static_cast<uint32_t>(freq(rng));
    f[0] = f[0] + 1;
    f[1] = f[1] + 1;
    if (trial % 4 == 0) {  // Fibonacci weights: an unlimited code would run past 15 bits
      uint32_t a = 1, b = 1;
      for (size_t k = 0; k < std::min<size_t>(f.size(), 30); ++k) {
        f[k] = a;
        const uint32_t next = a + b;
        a = b;
        b = next;
      }
    }
    for (int limit : {7, 15}) {
      if ((size_t{1} << limit) < f.size()) continue;
      std::vector<uint8_t> lengths(f.size());
      io::huffman_code_lengths(f.data(), static_cast<int>(f.size()), limit, lengths.data());
      double kraft = 0.0;
      uint64_t cost = 0;
      int longest = 0;
      for (size_t s = 0; s < f.size(); ++s) {
        CHECK((f[s] == 0) == (lengths[s] == 0));
        if (lengths[s] == 0) continue;
        kraft += std::ldexp(1.0, -lengths[s]);
        cost += uint64_t{f[s]} * lengths[s];
        longest = std::max<int>(longest, lengths[s]);
      }
      CAPTURE(trial, limit, f.size());
      CHECK(kraft == 1.0);
      CHECK(longest <= limit);
      const HuffmanOracle oracle = huffman_oracle(f);
      CHECK(cost >= oracle.cost);
      if (oracle.depth <= limit) CHECK(cost == oracle.cost);  // the limit does not bind: optimal
    }
  }
}

}  // namespace
}  // namespace artseg
