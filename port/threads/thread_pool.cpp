#include "threads/thread_pool.hpp"

#include <system_error>

namespace artseg::threads {

ThreadPool::ThreadPool(uint32_t threads) {
  const uint32_t workers = threads > 1 ? threads - 1 : 0;
  workers_.reserve(workers);
  for (uint32_t k = 0; k < workers; ++k) {
    try {
      workers_.emplace_back([this] { work(); });
    } catch (const std::system_error&) {
      break;  // the system makes no more threads: the pool is smaller
    }
  }
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::parallel_for(void* user, uint32_t count, artseg_task_fn task, void* context) {
  static_cast<ThreadPool*>(user)->run(count, task, context);
}

void ThreadPool::take_tasks() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < count_) {
    const uint32_t index = next_++;
    const artseg_task_fn task = task_;
    void* const context = context_;
    lock.unlock();
    task(context, index);
    lock.lock();
  }
}

void ThreadPool::run(uint32_t count, artseg_task_fn task, void* context) {
  if (count == 0) return;
  if (workers_.empty() || count == 1) {
    for (uint32_t i = 0; i < count; ++i) task(context, i);
    return;
  }
  const std::lock_guard<std::mutex> call(call_mutex_);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    task_ = task;
    context_ = context;
    count_ = count;
    next_ = 0;
    busy_workers_ = static_cast<uint32_t>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  take_tasks();
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return busy_workers_ == 0; });
}

void ThreadPool::work() {
  uint64_t seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    take_tasks();
    bool last = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      last = --busy_workers_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace artseg::threads
