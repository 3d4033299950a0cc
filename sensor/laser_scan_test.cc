#include "sensor/laser_scan.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

LaserScan ScanWithAngles(const std::vector<float>& angles) {
  LaserScan scan;
  for (const float angle : angles) scan.beams.push_back({angle, 1.f, 0.f, 0.f});
  return scan;
}

TEST(BeamAngleStepTest, IsTheSmallestStepBetweenNeighbours) {
  // The beams at 0.3 and 0.4 were dropped (no return): the gap is three steps.
  EXPECT_FLOAT_EQ(BeamAngleStep(ScanWithAngles({0.f, 0.1f, 0.2f, 0.5f})), 0.1f);
  // A scanner that turns clockwise.
  EXPECT_FLOAT_EQ(BeamAngleStep(ScanWithAngles({0.5f, 0.25f, 0.f})), 0.25f);
}

TEST(BeamAngleStepTest, IsZeroWithoutTwoBeams) {
  EXPECT_EQ(BeamAngleStep(ScanWithAngles({})), 0.f);
  EXPECT_EQ(BeamAngleStep(ScanWithAngles({0.3f})), 0.f);
  EXPECT_EQ(BeamAngleStep(ScanWithAngles({0.3f, 0.3f})), 0.f);
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
