#include "common/thread_pool.h"

#include <atomic>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

TEST(ParallelForStridedTest, EveryIndexOnceOnItsFixedThread) {
  for (const int num_threads : {1, 2, 3}) {
    std::vector<int> thread_of(10, -1);
    ParallelForStrided(num_threads, thread_of.size(),
                       [&thread_of](const size_t i, const int thread) {
                         EXPECT_EQ(thread_of[i], -1) << "index " << i;
                         thread_of[i] = thread;
                       });
    for (size_t i = 0; i < thread_of.size(); ++i) {
      EXPECT_EQ(thread_of[i], static_cast<int>(i % num_threads)) << i;
    }
  }
  // More threads than work: only as many as there are indices.
  std::vector<int> thread_of(2, -1);
  ParallelForStrided(8, 2, [&thread_of](const size_t i, const int thread) {
    thread_of[i] = thread;
  });
  EXPECT_EQ(thread_of, (std::vector<int>{0, 1}));
  ParallelForStrided(4, 0, [](size_t, int) { ADD_FAILURE() << "no work"; });
}

TEST(ThreadPoolTest, RunsEveryWorkItem) {
  std::atomic<int> sum{0};
  {
    ThreadPool pool(2);
    for (int i = 1; i <= 100; ++i) pool.Schedule([&sum, i]() { sum += i; });
    pool.WaitUntilIdle();
    EXPECT_EQ(sum.load(), 5050);
    pool.Schedule([&sum]() { sum += 1; });
  }  // The destructor finishes the last item.
  EXPECT_EQ(sum.load(), 5051);
}

TEST(ThreadPoolTest, ZeroThreadsRunsInline) {
  ThreadPool pool(0);
  int value = 0;
  pool.Schedule([&value]() { value = 7; });
  EXPECT_EQ(value, 7);
  pool.WaitUntilIdle();
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
