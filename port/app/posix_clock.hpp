// The POSIX monotonic clock, as the estimator's timing hook wants it.
#pragma once

namespace artseg::app {

// Seconds from an arbitrary fixed origin (CLOCK_MONOTONIC); user is unused.
double monotonic_seconds(void* user);

}  // namespace artseg::app
