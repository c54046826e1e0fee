// The constants of the DEFLATE format (RFC 1951 section 3.2), shared by the
// decoder (inflate.cpp) and the encoder (deflate.cpp).
#pragma once

#include <array>
#include <cstdint>

namespace artseg::io::deflate_format {

inline constexpr int kMaxCodeBits = 15;           // longest literal/length or distance code
inline constexpr int kMaxCodeLengthCodeBits = 7;  // longest code of the code-length alphabet
inline constexpr int kLiteralLengthSymbols = 288;  // 286 and 287 take part in the fixed code only
inline constexpr int kUsableLiteralLengthSymbols = 286;
inline constexpr int kDistanceSymbols = 32;  // 30 and 31 take part in the fixed code only
inline constexpr int kUsableDistanceSymbols = 30;
inline constexpr int kCodeLengthSymbols = 19;
inline constexpr int kEndOfBlock = 256;
inline constexpr int kFirstLengthSymbol = 257;
inline constexpr int kMinMatch = 3;
inline constexpr int kMaxMatch = 258;
inline constexpr int kWindowSize = 32768;
inline constexpr int kMaxStoredBlock = 65535;

// Block types (BTYPE).
inline constexpr uint32_t kBlockStored = 0;
inline constexpr uint32_t kBlockFixed = 1;
inline constexpr uint32_t kBlockDynamic = 2;

// Length symbols 257..285: base length and extra bits (section 3.2.5).
inline constexpr std::array<uint16_t, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,
                                                         15, 17, 19, 23, 27, 31, 35, 43, 51,  59,
                                                         67, 83, 99, 115, 131, 163, 195, 227, 258};
inline constexpr std::array<uint8_t, 29> kLengthExtraBits = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1,
                                                             1, 1, 2, 2, 2, 2, 3, 3, 3, 3,
                                                             4, 4, 4, 4, 5, 5, 5, 5, 0};
// Distance symbols 0..29.
inline constexpr std::array<uint16_t, 30> kDistanceBase = {
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
inline constexpr std::array<uint8_t, 30> kDistanceExtraBits = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,
                                                               4, 4, 5, 5, 6, 6, 7, 7,  8,  8,
                                                               9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
// The order in which a dynamic block lists the code-length code's lengths (section 3.2.7).
inline constexpr std::array<uint8_t, kCodeLengthSymbols> kCodeLengthOrder = {
    16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// The fixed code's literal/length code length of a symbol (section 3.2.6); every
// fixed distance code is 5 bits.
constexpr int fixed_literal_length_bits(int symbol) {
  return symbol < 144 ? 8 : symbol < 256 ? 9 : symbol < 280 ? 7 : 8;
}
inline constexpr int kFixedDistanceBits = 5;

}  // namespace artseg::io::deflate_format
