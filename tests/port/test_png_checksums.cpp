// CRC-32 and Adler-32 against their definitions, computed the slow way.
#include <catch2/catch.hpp>

#include <random>

#include "io/adler32.hpp"
#include "io/crc32.hpp"
#include "png_test_support.hpp"

namespace artseg {
namespace {

// Oracle: the CRC bit by bit (PNG specification annex D, without the table).
uint32_t crc32_bitwise(const uint8_t* data, size_t size) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

// Oracle: Adler-32 with a reduction after every byte (RFC 1950 section 9).
uint32_t adler32_slow(const uint8_t* data, size_t size) {
  uint32_t a = 1, b = 0;
  for (size_t i = 0; i < size; ++i) {
    a = (a + data[i]) % 65521u;
    b = (b + a) % 65521u;
  }
  return b << 16 | a;
}

const uint8_t* bytes_of(const char* s) { return reinterpret_cast<const uint8_t*>(s); }

TEST_CASE("CRC-32 and Adler-32: published check values") {
  CHECK(io::crc32(0, bytes_of("123456789"), 9) == 0xCBF43926u);  // the CRC-32 check value
  CHECK(io::crc32(0, bytes_of("IEND"), 4) == 0xAE426082u);       // every PNG's IEND CRC
  CHECK(io::adler32(1, bytes_of("Wikipedia"), 9) == 0x11E60398u);
  CHECK(io::crc32(0, nullptr, 0) == 0u);
  CHECK(io::adler32(1, nullptr, 0) == 1u);
}

TEST_CASE("CRC-32 and Adler-32 equal the slow definitions, in one piece or continued") {
  std::mt19937_64 rng(501);
  for (size_t size : {size_t{1}, size_t{3}, size_t{4}, size_t{7}, size_t{100}, size_t{5551}, size_t{5552}, size_t{5553},
                      size_t{20000}, size_t{70001}}) {
    const test::Bytes data = test::structured_bytes(rng, size);
    CHECK(io::crc32(0, data.data(), size) == crc32_bitwise(data.data(), size));
    CHECK(io::adler32(1, data.data(), size) == adler32_slow(data.data(), size));
    const size_t half = size / 3;
    CHECK(io::crc32(io::crc32(0, data.data(), half), data.data() + half, size - half) == crc32_bitwise(data.data(), size));
    CHECK(io::adler32(io::adler32(1, data.data(), half), data.data() + half, size - half) ==
          adler32_slow(data.data(), size));
  }
  // All bytes 0xFF: the largest sums between reductions.
  const test::Bytes ones(100000, 0xFF);
  CHECK(io::adler32(1, ones.data(), ones.size()) == adler32_slow(ones.data(), ones.size()));
}

}  // namespace
}  // namespace artseg
