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

  // Tasks worth splitting work into: 1 without a parallel-for.
  uint32_t tasks() const { return run != nullptr ? max_tasks : 1u; }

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
  template <typename Task>
  static void trampoline(void* context, uint32_t index) {
    (*static_cast<Task*>(context))(index);
  }
};

}  // namespace artseg
