#include "app/posix_clock.hpp"

#include <ctime>

namespace artseg::app {

double monotonic_seconds(void* /*user*/) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace artseg::app
