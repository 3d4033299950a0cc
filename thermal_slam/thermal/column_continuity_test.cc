// CutDiscontinuousColumns: the parts of extruded columns that the thermal
// image shows to be another surface are dropped, real walls are kept.

#include <vector>

#include "gtest/gtest.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr double kSpacing = 0.05;

proto::ColumnContinuityOptions Options() {
  proto::ColumnContinuityOptions options;
  options.set_enabled(true);
  options.set_max_step(0.6);
  options.set_max_gradient(5.);
  options.set_min_resume_points(3);
  return options;
}

// One column from z = -0.35 to 2.55 (the laser at z = 0) whose temperature at
// height z is temperature(z).
template <typename F>
std::vector<ThermalPoint> Column(int column, F temperature) {
  std::vector<ThermalPoint> points;
  for (int i = 0; i <= 58; ++i) {
    const float z = static_cast<float>(-0.35 + i * kSpacing);
    ThermalPoint point{};
    point.position = Eigen::Vector3f(1.f, 0.1f * column, z);
    point.normal = Eigen::Vector2f(-1.f, 0.f);  // facing the laser
    point.temperature = temperature(z);
    point.column = column;
    points.push_back(point);
  }
  return points;
}

TEST(ColumnContinuityTest, KeepsOnlyTheRailBandOfARailColumn) {
  // A handrail 0.15-0.65 m above the floor (laser 0.40 m above it: z -0.25 to
  // 0.25) at 14 degC; below it the camera sees the floor (17), above the
  // ceiling (16).
  std::vector<ThermalPoint> points = Column(0, [](float z) {
    return z < -0.25f ? 17.f : (z <= 0.25f ? 14.f : 16.f);
  });
  CutDiscontinuousColumns(kSpacing, Options(), &points);
  ASSERT_FALSE(points.empty());
  for (const ThermalPoint& p : points) {
    EXPECT_GE(p.position.z(), -0.25f - 1e-4f);
    EXPECT_LE(p.position.z(), 0.25f + 1e-4f);
    EXPECT_EQ(p.temperature, 14.f);
  }
  EXPECT_EQ(points.size(), 11u);  // -0.25 ... 0.25
}

TEST(ColumnContinuityTest, CutsAWindowOpeningAndResumesOnTheLintel) {
  // A wall whose temperature rises 0.2 degC/m, with a window from z 0.525 to
  // 1.775 (glass at 12 degC) framed by a 0.1 m band 5 degC warmer.
  auto wall = [](float z) { return 28.f + 0.2f * z; };
  std::vector<ThermalPoint> points = Column(3, [&](float z) {
    if (z > 0.525f && z < 1.775f) return 12.f;
    if (z > 0.425f && z < 1.875f) return wall(z) + 5.f;
    return wall(z);
  });
  const size_t before = points.size();
  CutDiscontinuousColumns(kSpacing, Options(), &points);
  int below = 0, above = 0;
  for (const ThermalPoint& p : points) {
    EXPECT_NEAR(p.temperature, wall(p.position.z()), 1e-4)
        << "z = " << p.position.z();
    if (p.position.z() < 0.45f) ++below;
    if (p.position.z() > 1.85f) ++above;
  }
  EXPECT_EQ(below, 16);  // -0.35 ... 0.40
  EXPECT_EQ(above, 14);  // 1.90 ... 2.55
  EXPECT_LT(points.size(), before);
}

TEST(ColumnContinuityTest, AnIsolatedOutlierDoesNotCutAWall) {
  std::vector<ThermalPoint> points = Column(1, [](float z) {
    return std::abs(z - 1.f) < 0.01f ? 35.f : 25.f + 0.1f * z;
  });
  CutDiscontinuousColumns(kSpacing, Options(), &points);
  EXPECT_EQ(points.size(), 58u);  // all but the outlier
  for (const ThermalPoint& p : points) EXPECT_LT(p.temperature, 30.f);
}

TEST(ColumnContinuityTest, ColumnsAreIndependentAndDisabledIsANoOp) {
  std::vector<ThermalPoint> points =
      Column(0, [](float z) { return z > 0.325f ? 10.f : 20.f; });
  const std::vector<ThermalPoint> wall = Column(1, [](float) { return 20.f; });
  points.insert(points.end(), wall.begin(), wall.end());
  std::vector<ThermalPoint> unchanged = points;
  proto::ColumnContinuityOptions disabled = Options();
  disabled.set_enabled(false);
  CutDiscontinuousColumns(kSpacing, disabled, &unchanged);
  EXPECT_EQ(unchanged.size(), points.size());
  CutDiscontinuousColumns(kSpacing, Options(), &points);
  int column_0 = 0, column_1 = 0;
  for (const ThermalPoint& p : points) (p.column == 0 ? column_0 : column_1)++;
  EXPECT_EQ(column_0, 14);  // -0.35 ... 0.30
  EXPECT_EQ(column_1, 59);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
