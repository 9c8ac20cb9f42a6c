#include "humanoid_skills/common/thread_pool.h"

#include <algorithm>
#include <chrono>

namespace humanoid_skills {
namespace {
inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls `done` for up to `spin` (checking the clock every 64 polls); true if it became true.
template <class Pred>
bool spinUntil(Pred done, std::chrono::microseconds spin) {
  if (spin.count() <= 0) return done();
  const auto until = std::chrono::steady_clock::now() + spin;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpuRelax();
    }
    if (std::chrono::steady_clock::now() >= until) return done();
  }
}
}  // namespace

ThreadPool::ThreadPool(int num_threads, std::function<void()> thread_init, int spin_us, bool fixed_chunks)
    : num_threads_(std::max(1, num_threads)), fixed_chunks_(fixed_chunks), spin_(std::max(0, spin_us)) {
  for (int i = 1; i < num_threads_; ++i) {
    workers_.emplace_back([this, thread_init] {
      if (thread_init) thread_init();
      workerLoop();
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
  if (n <= 0) return;
  if (num_threads_ == 1 || n == 1) {
    fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &fn;
    task_n_ = n;
    task_grain_ = fixed_chunks_ ? (n + num_threads_ - 1) / num_threads_ : std::max(1, n / (16 * num_threads_));
    next_.store(0, std::memory_order_relaxed);
    pending_.store(num_threads_ - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_cv_.notify_all();
  runChunks();
  if (!spinUntil([this] { return pending_.load(std::memory_order_acquire) == 0; }, spin_)) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_cv_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
  }
}

void ThreadPool::runChunks() {
  const int n = task_n_, grain = task_grain_;
  for (;;) {
    const int begin = next_.fetch_add(grain, std::memory_order_relaxed);
    if (begin >= n) return;
    (*task_)(begin, std::min(n, begin + grain));
  }
}

void ThreadPool::workerLoop() {
  unsigned long seen = 0;
  for (;;) {
    spinUntil([&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; }, spin_);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; });
      if (stop_) return;
      seen = generation_.load(std::memory_order_acquire);
    }
    // task_, task_n_ and task_grain_ stay fixed until this worker has counted itself off below.
    runChunks();
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_cv_.notify_one();
    }
  }
}

}  // namespace humanoid_skills
