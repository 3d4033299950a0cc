#include "common/thread_pool.h"

#include <algorithm>

#include "glog/logging.h"

namespace thermal_slam {
namespace common {

ThreadPool::ThreadPool(const int num_threads) {
  CHECK_GE(num_threads, 0);
  for (int i = 0; i < num_threads; ++i) {
    workers_.emplace_back([this]() { DoWork(); });
  }
}

ThreadPool::~ThreadPool() {
  {
    absl::MutexLock lock(&mutex_);
    running_ = false;
  }
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::Schedule(std::function<void()> work_item) {
  if (workers_.empty()) {
    work_item();
    return;
  }
  absl::MutexLock lock(&mutex_);
  CHECK(running_);
  queue_.push_back(std::move(work_item));
  ++in_flight_;
}

void ThreadPool::WaitUntilIdle() {
  absl::MutexLock lock(&mutex_);
  mutex_.Await(absl::Condition(
      +[](int* in_flight) { return *in_flight == 0; }, &in_flight_));
}

void ThreadPool::DoWork() {
  for (;;) {
    std::function<void()> work_item;
    {
      absl::MutexLock lock(&mutex_);
      mutex_.Await(absl::Condition(
          +[](ThreadPool* pool) ABSL_EXCLUSIVE_LOCKS_REQUIRED(pool->mutex_) {
            return !pool->queue_.empty() || !pool->running_;
          },
          this));
      if (queue_.empty()) return;  // not running and nothing left
      work_item = std::move(queue_.front());
      queue_.pop_front();
    }
    work_item();
    absl::MutexLock lock(&mutex_);
    --in_flight_;
  }
}

void ParallelForStrided(const int num_threads, const size_t n,
                        const std::function<void(size_t i, int thread)>& work) {
  CHECK_GE(num_threads, 1);
  const int used = static_cast<int>(std::min<size_t>(
      static_cast<size_t>(num_threads), std::max<size_t>(n, 1)));
  const auto run = [&work, n, used](const int thread) {
    for (size_t i = static_cast<size_t>(thread); i < n; i += used) {
      work(i, thread);
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < used; ++t) helpers.emplace_back(run, t);
  run(0);
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace common
}  // namespace thermal_slam
