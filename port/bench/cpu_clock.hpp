// The benchmark's clock: this thread's CPU time, in seconds. On a shared,
// loaded machine wall time mostly measures the other processes; CPU time is
// what one core spends on the estimator (the "one core" targets).
#pragma once

namespace artseg::bench {

double cpu_seconds(void* user);  // the artseg_set_clock signature
inline double cpu_ms() { return 1e3 * cpu_seconds(nullptr); }

}  // namespace artseg::bench
