#pragma once
/// A fixed pool of worker threads that runs one parallel-for at a time (the env batch step, the
/// feature batch).
/// Threads poll for up to `spin_us` before sleeping on a condition variable, so back-to-back steps
/// (~0.1-1 ms each) do not pay a wake-up (~50-100 us) each time; polling burns that CPU time when
/// the next step is late (lock-step waits on other nodes), hence configurable.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace humanoid_skills {

class ThreadPool {
 public:
  /// `num_threads` workers including the calling thread (1 = run inline, no workers).
  /// `thread_init` runs once on every worker thread before its first task. `fixed_chunks`: one
  /// chunk of n / threads items per thread instead (the earlier scheme, kept for benchmarks).
  explicit ThreadPool(int num_threads, std::function<void()> thread_init = {}, int spin_us = 1000,
                      bool fixed_chunks = false);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return num_threads_; }
  /// Runs fn(begin, end) over contiguous chunks of [0, n) and returns when all are done. The chunks
  /// are small (about n / (16 x threads) items) and handed out in order from a shared counter, so a
  /// thread that starts late (a worker waking from sleep) or draws slow items takes fewer of them
  /// instead of holding up the rest. The caller's thread works too. fn must not depend on which
  /// thread runs a chunk, nor on how [0, n) is cut. Nothing runs for n <= 0.
  void parallelFor(int n, const std::function<void(int, int)>& fn);

 private:
  void workerLoop();
  /// Takes chunks of the current task until none is left.
  void runChunks();

  int num_threads_;
  bool fixed_chunks_;
  std::chrono::microseconds spin_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(int, int)>* task_ = nullptr;
  int task_n_ = 0;
  int task_grain_ = 1;
  std::atomic<int> next_{0};  ///< first item of the next chunk to hand out
  std::atomic<unsigned long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace humanoid_skills
