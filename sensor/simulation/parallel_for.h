#ifndef THERMAL_SLAM_SENSOR_SIMULATION_PARALLEL_FOR_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_PARALLEL_FOR_H_

#include <algorithm>
#include <functional>

#include "common/thread_pool.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// Calls body(begin, end) on consecutive ranges covering [0, n), on 'pool's
// threads (inline when 'pool' is null), and returns when all are done. The
// bodies must only write disjoint data; results then do not depend on the
// number of threads.
inline void ParallelFor(common::ThreadPool* pool, int n,
                        const std::function<void(int, int)>& body) {
  if (pool == nullptr || pool->num_threads() == 0 || n < 2) {
    body(0, n);
    return;
  }
  // A few ranges per thread balance uneven work (rays into open space are
  // cheaper than rays along cluttered walls).
  const int ranges = std::min(n, 4 * pool->num_threads());
  for (int i = 0; i < ranges; ++i) {
    const int begin = static_cast<int>(static_cast<int64_t>(n) * i / ranges);
    const int end =
        static_cast<int>(static_cast<int64_t>(n) * (i + 1) / ranges);
    pool->Schedule([&body, begin, end] { body(begin, end); });
  }
  pool->WaitUntilIdle();
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_PARALLEL_FOR_H_
