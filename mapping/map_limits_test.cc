#include "mapping/map_limits.h"

#include <limits>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

TEST(MapLimitsTest, CellIndexAndCenterAreConsistent) {
  const MapLimits limits(0.1, Eigen::Vector2d(1., 2.), CellLimits{10, 20});
  EXPECT_DOUBLE_EQ(limits.min().x(), 0.);
  EXPECT_DOUBLE_EQ(limits.min().y(), 0.);
  EXPECT_TRUE((limits.GetCellIndex(Eigen::Vector2f(0.05f, 0.05f)) ==
               Eigen::Array2i(0, 0))
                  .all());
  EXPECT_TRUE((limits.GetCellIndex(Eigen::Vector2f(0.95f, 1.97f)) ==
               Eigen::Array2i(9, 19))
                  .all());
  EXPECT_TRUE((limits.GetCellIndex(Eigen::Vector2f(-0.01f, 0.5f)) ==
               Eigen::Array2i(-1, 5))
                  .all());
  const Eigen::Vector2f center = limits.GetCellCenter(Eigen::Array2i(3, 7));
  EXPECT_NEAR(center.x(), 0.35f, 1e-6f);
  EXPECT_NEAR(center.y(), 0.75f, 1e-6f);
  EXPECT_TRUE((limits.GetCellIndex(center) == Eigen::Array2i(3, 7)).all());
  EXPECT_TRUE(limits.Contains(Eigen::Array2i(9, 19)));
  EXPECT_FALSE(limits.Contains(Eigen::Array2i(10, 0)));
  EXPECT_FALSE(limits.Contains(Eigen::Array2i(0, -1)));
}

TEST(MapLimitsTest, FarAndNonFinitePointsSaturate) {
  const MapLimits limits(0.05, Eigen::Vector2d(1., 2.), CellLimits{40, 40});
  const Eigen::Array2i far =
      limits.GetCellIndex(Eigen::Vector2f(1.7e11f, -1.7e11f));
  EXPECT_EQ(far.x(), 1 << 29);
  EXPECT_EQ(far.y(), -(1 << 29));
  const Eigen::Array2i nan = limits.GetCellIndex(
      Eigen::Vector2f(std::numeric_limits<float>::quiet_NaN(), 0.f));
  EXPECT_EQ(nan.x(), -(1 << 29));
  EXPECT_FALSE(limits.Contains(far));
  EXPECT_FALSE(limits.Contains(nan));
}

TEST(MapLimitsTest, ProtoRoundTripAndErrors) {
  const MapLimits limits(0.05, Eigen::Vector2d(-1., 3.), CellLimits{4, 5});
  const absl::StatusOr<MapLimits> restored =
      MapLimits::FromProto(limits.ToProto());
  ASSERT_TRUE(restored.ok()) << restored.status();
  EXPECT_EQ(restored->resolution(), 0.05);
  EXPECT_EQ(restored->max(), limits.max());
  EXPECT_EQ(restored->cell_limits().num_x_cells, 4);
  EXPECT_EQ(restored->cell_limits().num_y_cells, 5);

  proto::MapLimits2D bad = limits.ToProto();
  bad.set_resolution(0.);
  EXPECT_NE(MapLimits::FromProto(bad).status().message().find("resolution"),
            std::string::npos);
  bad = limits.ToProto();
  bad.mutable_cell_limits()->set_num_x_cells(-3);
  EXPECT_NE(MapLimits::FromProto(bad).status().message().find("cell_limits"),
            std::string::npos);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
