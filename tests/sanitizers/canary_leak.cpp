// Sanitizer canary: loses the only pointer to a heap block. LeakSanitizer (ASan with
// detect_leaks=1) must report it at exit and make the exit status non-zero.
#include <cstdlib>

namespace {
void* volatile g_block = nullptr;  // volatile: the allocation cannot be optimised away
}

int main() {
  g_block = std::malloc(64);
  g_block = nullptr;
  return 0;
}
