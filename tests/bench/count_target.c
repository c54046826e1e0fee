/* A program whose instructions are nearly all one loop of its own: the target
 * on which tests/bench/qemu_insn_count.sh compares the qemu plugin's count
 * with callgrind's. */
#include <stdio.h>

int main(void) {
  volatile unsigned long sum = 0;
  for (unsigned long k = 0; k < 10000000ul; ++k) sum += k;
  printf("%lu\n", (unsigned long)sum);
  return 0;
}
