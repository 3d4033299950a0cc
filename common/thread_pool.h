#ifndef THERMAL_SLAM_COMMON_THREAD_POOL_H_
#define THERMAL_SLAM_COMMON_THREAD_POOL_H_

#include <deque>
#include <functional>
#include <thread>
#include <vector>

#include "absl/synchronization/mutex.h"

namespace thermal_slam {
namespace common {

// A fixed number of worker threads running scheduled work items in FIFO order.
// With zero threads, Schedule() runs the work item at once on the calling
// thread (useful for deterministic single-threaded runs and tests).
class ThreadPool {
 public:
  explicit ThreadPool(int num_threads);
  // Finishes every scheduled work item, then joins the workers.
  ~ThreadPool();

  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void Schedule(std::function<void()> work_item);
  // Blocks until every work item scheduled so far has finished.
  void WaitUntilIdle();
  int num_threads() const { return static_cast<int>(workers_.size()); }

 private:
  void DoWork();

  absl::Mutex mutex_;
  bool running_ ABSL_GUARDED_BY(mutex_) = true;
  int in_flight_ ABSL_GUARDED_BY(mutex_) = 0;
  std::deque<std::function<void()>> queue_ ABSL_GUARDED_BY(mutex_);
  std::vector<std::thread> workers_;
};

// Runs work(i, thread) for every i in [0, n) on 'num_threads' threads, the
// calling one included (at most n of them): thread t takes i = t,
// t + num_threads, ..., so which thread does what is fixed. Returns when all
// are done. For short bursts (a batch of records, one optimisation's search)
// where a pool would sit idle in between.
void ParallelForStrided(int num_threads, size_t n,
                        const std::function<void(size_t i, int thread)>& work);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_THREAD_POOL_H_
