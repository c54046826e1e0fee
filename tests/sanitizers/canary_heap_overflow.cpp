// Sanitizer canary: writes one byte past a heap block. AddressSanitizer must report a
// heap-buffer-overflow and stop the program at the write.
#include <cstdio>
#include <cstdlib>

int main() {
  // volatile: neither the compiler nor UBSan's object-size check sees the overflow,
  // so the report is AddressSanitizer's own.
  volatile std::size_t size = 8;
  // A volatile store: the optimiser may not drop it as dead before the free().
  volatile char* block = static_cast<volatile char*>(std::malloc(size));
  volatile std::size_t index = size;
  block[index] = 1;
  std::puts("canary: went on after the error");
  std::free(const_cast<char*>(block));
  return 0;
}
