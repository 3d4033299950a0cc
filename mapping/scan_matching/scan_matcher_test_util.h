#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_MATCHER_TEST_UTIL_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_MATCHER_TEST_UTIL_H_

#include <cmath>

#include "common/math.h"
#include "common/rigid_transform.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// Expects 'actual' within 'translation' metres and 'angle' radians of
// 'expected'.
inline void ExpectNearPose(const common::Rigid2d& expected,
                           const common::Rigid2d& actual,
                           const double translation, const double angle) {
  EXPECT_LT((expected.translation() - actual.translation()).norm(), translation)
      << "expected " << expected << ", got " << actual;
  EXPECT_LT(std::abs(common::NormalizeAngleDifference(
                expected.rotation().angle() - actual.rotation().angle())),
            angle)
      << "expected " << expected << ", got " << actual;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_MATCHER_TEST_UTIL_H_
