#include "thermal_slam/curing/alerts.h"

#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using testing::Hours;
using testing::MakeSample;

MeasurementPoint Point(int64_t id, int64_t wall_id,
                       std::vector<Sample> samples) {
  MeasurementPoint point;
  point.id = id;
  point.wall_id = wall_id;
  point.position = Eigen::Vector3d(id, 2. * id, 0.5);
  point.u = 0.1 * id;
  point.v = 0.5;
  point.samples = std::move(samples);
  return point;
}

TEST(AlertsTest, BelowMinimum) {
  // Minimum 5 degC: 8 degC is fine, 4 degC at 24 h alerts with value 4.
  const proto::CuringOptions options = DefaultCuringOptions();
  SiteSeries site;
  site.points = {Point(3, 1, {MakeSample(1, 0., 8.), MakeSample(2, 24., 4.)})};
  const auto alerts = FindBelowMinimumAlerts(site, options.alerts());
  ASSERT_EQ(alerts.size(), 1u);
  EXPECT_EQ(alerts[0].kind, AlertKind::kBelowMinimum);
  EXPECT_EQ(alerts[0].point_id, 3);
  EXPECT_EQ(alerts[0].session_id, 2);
  EXPECT_EQ(alerts[0].time, Hours(24));
  EXPECT_NEAR(alerts[0].value, 4., 1e-6);
  EXPECT_EQ(alerts[0].threshold, 5.);
  EXPECT_EQ(alerts[0].position, Eigen::Vector3d(3., 6., 0.5));
}

TEST(AlertsTest, CoolingRate) {
  // Limit 3 degC/h, intervals of at least 0.5 h:
  //  point 1: 30 -> 20 degC in 2 h = 5 degC/h: alert at 2 h, value 5;
  //  point 2: 30 -> 29 degC in 0.1 h = 10 degC/h but too short: none;
  //  point 3: 30 -> 25 degC in 2 h = 2.5 degC/h: none;
  //  point 4: warming 20 -> 40 degC in 1 h: none.
  const proto::CuringOptions options = DefaultCuringOptions();
  SiteSeries site;
  site.points = {Point(1, 1, {MakeSample(1, 0., 30.), MakeSample(2, 2., 20.)}),
                 Point(2, 1, {MakeSample(1, 0., 30.), MakeSample(2, 0.1, 29.)}),
                 Point(3, 1, {MakeSample(1, 0., 30.), MakeSample(2, 2., 25.)}),
                 Point(4, 1, {MakeSample(1, 0., 20.), MakeSample(2, 1., 40.)})};
  const auto alerts = FindCoolingRateAlerts(site, options.alerts());
  ASSERT_EQ(alerts.size(), 1u);
  EXPECT_EQ(alerts[0].kind, AlertKind::kCoolingRate);
  EXPECT_EQ(alerts[0].point_id, 1);
  EXPECT_EQ(alerts[0].time, Hours(2));
  EXPECT_NEAR(alerts[0].value, 5., 1e-6);
}

TEST(AlertsTest, DifferentialWithinAWall) {
  // Limit 20 degC. Session 1, wall 1: 20, 45 and 30 degC -> 45 - 20 = 25:
  // alert on point 1 (coldest) with point 2 (warmest). Wall 2: 20 and 35 ->
  // 15, none; 10 degC on wall 2 vs 45 on wall 1 are different elements.
  // Session 2, wall 1: 25 and 40 -> 15, none.
  const proto::CuringOptions options = DefaultCuringOptions();
  SiteSeries site;
  site.points = {
      Point(1, 1, {MakeSample(1, 0., 20.), MakeSample(2, 24., 25.)}),
      Point(2, 1, {MakeSample(1, 0.1, 45.), MakeSample(2, 24.1, 40.)}),
      Point(5, 1, {MakeSample(1, 0.2, 30.)}),
      Point(3, 2, {MakeSample(1, 0., 20.)}),
      Point(4, 2, {MakeSample(1, 0., 35.)}),
      Point(6, 2, {MakeSample(2, 24., 22.)})};
  const auto alerts = FindDifferentialAlerts(site, options.alerts());
  ASSERT_EQ(alerts.size(), 1u);
  EXPECT_EQ(alerts[0].kind, AlertKind::kDifferential);
  EXPECT_EQ(alerts[0].wall_id, 1);
  EXPECT_EQ(alerts[0].session_id, 1);
  EXPECT_EQ(alerts[0].point_id, 1);
  EXPECT_EQ(alerts[0].other_point_id, 2);
  EXPECT_EQ(alerts[0].other_position, Eigen::Vector3d(2., 4., 0.5));
  EXPECT_NEAR(alerts[0].value, 25., 1e-6);
}

TEST(AlertsTest, AllAlertsInTimeOrder) {
  const proto::CuringOptions options = DefaultCuringOptions();
  SiteSeries site;
  site.points = {Point(1, 1, {MakeSample(1, 0., 30.), MakeSample(2, 2., 4.)}),
                 Point(2, 1, {MakeSample(1, 0., 3.)})};
  // 0 h: point 2 below minimum (3); 30 - 3 = 27 differential.
  // 2 h: point 1 below minimum (4) and cooling (30 - 4) / 2 = 13 degC/h.
  const auto alerts = FindAlerts(site, options.alerts());
  ASSERT_EQ(alerts.size(), 4u);
  EXPECT_EQ(alerts[0].kind, AlertKind::kBelowMinimum);
  EXPECT_EQ(alerts[1].kind, AlertKind::kDifferential);
  EXPECT_NEAR(alerts[1].value, 27., 1e-6);
  EXPECT_EQ(alerts[2].kind, AlertKind::kBelowMinimum);
  EXPECT_EQ(alerts[3].kind, AlertKind::kCoolingRate);
  EXPECT_NEAR(alerts[3].value, 13., 1e-6);
  EXPECT_EQ(AlertKindName(alerts[3].kind), "cooling rate");
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
