// Sanitizer canary: overflows a signed int. UndefinedBehaviorSanitizer must report it
// and stop the program there (-fno-sanitize-recover=all, halt_on_error=1).
#include <climits>
#include <cstdio>

int main() {
  volatile int large = INT_MAX;  // volatile: the compiler cannot fold the overflow
  const int overflowed = large + 1;
  std::printf("canary: went on after the error (%d)\n", overflowed);
  return 0;
}
