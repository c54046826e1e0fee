// A parallel-for for tests (artseg_set_parallel_for's contract): runs the
// tasks on the calling thread, last to first, so that a task writing outside
// its share, or a gathering that assumed the serial order of writes, shows in
// the results; it counts the calls and tasks and notes a call with more tasks
// than max_tasks (which would break the contract).
#pragma once

#include <cstdint>

#include "artseg/artseg.h"

namespace artseg::test {

struct ReversedTasks {
  uint32_t max_tasks = ARTSEG_MAX_TASKS;
  int calls = 0;
  uint32_t tasks_run = 0;
  bool too_many = false;  // some call had 0 or more than max_tasks tasks

  static void run(void* user, uint32_t count, artseg_task_fn task, void* context) {
    auto* self = static_cast<ReversedTasks*>(user);
    ++self->calls;
    self->tasks_run += count;
    self->too_many = self->too_many || count == 0 || count > self->max_tasks;
    for (uint32_t i = count; i-- > 0;) task(context, i);
  }
};

}  // namespace artseg::test
