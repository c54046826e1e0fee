// A fixed pool of threads as the estimator's parallel-for wants it
// (artseg_set_parallel_for): the calling thread and threads - 1 workers take
// the tasks of one call in turn from a shared counter.
//
//   artseg::threads::ThreadPool pool(2);
//   artseg_set_parallel_for(estimator, &ThreadPool::parallel_for, &pool, pool.threads());
//
// The workers are made by the constructor (the only allocation) and joined by
// the destructor; the pool must outlive the estimators it serves. Calls from
// several threads at once are taken one after the other.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "artseg/artseg.h"

namespace artseg::threads {

class ThreadPool {
 public:
  // threads >= 1 (0 is taken as 1); fewer when the system makes fewer.
  explicit ThreadPool(uint32_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // The caller and the workers.
  uint32_t threads() const { return static_cast<uint32_t>(workers_.size()) + 1; }

  // task(context, i) for every i in [0, count), returning when all returned.
  void run(uint32_t count, artseg_task_fn task, void* context);

  // An artseg_parallel_for_fn: user is the ThreadPool.
  static void parallel_for(void* user, uint32_t count, artseg_task_fn task, void* context);

 private:
  void work();
  // Takes the current call's tasks until none is left.
  void take_tasks();

  std::mutex call_mutex_;  // one call at a time
  std::mutex mutex_;       // the fields below
  std::condition_variable start_;
  std::condition_variable done_;
  uint64_t generation_ = 0;  // calls so far (a worker waits for a new one)
  bool stopping_ = false;
  artseg_task_fn task_ = nullptr;
  void* context_ = nullptr;
  uint32_t count_ = 0;
  uint32_t next_ = 0;         // the next task index to hand out
  uint32_t busy_workers_ = 0;  // workers still in the current call
  std::vector<std::thread> workers_;
};

}  // namespace artseg::threads
