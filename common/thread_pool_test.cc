#include "common/thread_pool.h"

#include <atomic>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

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
