#include "sim/thread_pool.h"

#include <algorithm>

namespace humanoid_skills::sim {

ThreadPool::ThreadPool(int num_threads, std::function<void()> thread_init)
    : num_threads_(std::max(1, num_threads)) {
  for (int i = 1; i < num_threads_; ++i) {
    workers_.emplace_back([this, i, thread_init] {
      if (thread_init) thread_init();
      workerLoop(i);
    });
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::parallelFor(int n, const std::function<void(int, int)>& fn) {
  if (num_threads_ == 1 || n <= 1) {
    fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &fn;
    task_n_ = n;
    pending_ = num_threads_ - 1;
    ++generation_;
  }
  start_cv_.notify_all();
  // The calling thread runs chunk 0.
  const int chunk = (n + num_threads_ - 1) / num_threads_;
  fn(0, std::min(n, chunk));
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
  task_ = nullptr;
}

void ThreadPool::workerLoop(int index) {
  unsigned long seen = 0;
  for (;;) {
    const std::function<void(int, int)>* task;
    int n;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      task = task_;
      n = task_n_;
    }
    const int chunk = (n + num_threads_ - 1) / num_threads_;
    const int begin = std::min(n, index * chunk), end = std::min(n, begin + chunk);
    if (begin < end) (*task)(begin, end);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

}  // namespace humanoid_skills::sim
