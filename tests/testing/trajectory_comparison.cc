#include "tests/testing/trajectory_comparison.h"

#include <algorithm>
#include <cmath>

#include "gtest/gtest.h"
#include "io/tum_trajectory.h"

namespace thermal_slam {
namespace testing {

double MaxPositionDistance(const std::string& tum_a, const std::string& tum_b) {
  const auto a = io::ReadTumTrajectory(tum_a);
  const auto b = io::ReadTumTrajectory(tum_b);
  EXPECT_TRUE(a.ok()) << a.status();
  EXPECT_TRUE(b.ok()) << b.status();
  if (!a.ok() || !b.ok()) return INFINITY;
  EXPECT_EQ(a->size(), b->size()) << tum_a << " and " << tum_b;
  if (a->size() != b->size()) return INFINITY;
  double max_distance = 0.;
  for (size_t i = 0; i < a->size(); ++i) {
    if ((*a)[i].time != (*b)[i].time) {
      ADD_FAILURE() << "pose " << i << ": different stamps in " << tum_a
                    << " and " << tum_b;
      return INFINITY;
    }
    max_distance = std::max(
        max_distance,
        ((*a)[i].pose.translation() - (*b)[i].pose.translation()).norm());
  }
  return max_distance;
}

}  // namespace testing
}  // namespace thermal_slam
