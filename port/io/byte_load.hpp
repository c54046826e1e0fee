// Little-endian loads of unaligned bytes, for the codecs' bit buffers (a memcpy
// the compiler turns into one load; no type punning through pointers).
#pragma once

#include <cstdint>
#include <cstring>

namespace artseg::io {

inline uint64_t load_le64(const uint8_t* p) {
  uint64_t v = 0;
  std::memcpy(&v, p, sizeof v);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  v = __builtin_bswap64(v);
#endif
  return v;
}

}  // namespace artseg::io
