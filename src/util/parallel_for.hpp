// A caller-supplied parallel-for (artseg_set_parallel_for), or none: then
// every task runs on the calling thread, in order.
#pragma once

#include <cstdint>

#include "artseg/artseg.h"

namespace artseg {

struct ParallelFor {
  artseg_parallel_for_fn run = nullptr;
  void* user = nullptr;
  uint32_t max_tasks = 1;

  // Tasks worth splitting work into: 1 without a parallel-for, never more
  // than ARTSEG_MAX_TASKS (the callers' per-task arrays).
  uint32_t tasks() const {
    if (run == nullptr || max_tasks < 1) return 1u;
    return max_tasks < ARTSEG_MAX_TASKS ? max_tasks : static_cast<uint32_t>(ARTSEG_MAX_TASKS);
  }

  // Calls task(i) for every i in [0, count) (count <= tasks()), through the
  // parallel-for when there is one and count > 1.
  template <typename Task>
  void for_each(uint32_t count, Task& task) const {
    if (run == nullptr || count <= 1) {
      for (uint32_t i = 0; i < count; ++i) task(i);
      return;
    }
    run(user, count, &trampoline<Task>, &task);
  }

 private:
  // noexcept: the library's tasks do not throw, and no exception may cross
  // the platform's (C) parallel-for.
  template <typename Task>
  static void trampoline(void* context, uint32_t index) noexcept {
    (*static_cast<Task*>(context))(index);
  }
};

}  // namespace artseg
