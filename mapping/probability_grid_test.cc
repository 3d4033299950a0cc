#include "mapping/probability_grid.h"

#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace {

MapLimits SmallLimits() {
  return MapLimits(0.1, Eigen::Vector2d(1., 1.), CellLimits{10, 10});
}

TEST(ProbabilityValuesTest, QuantizationRoundTrips) {
  for (float p = kMinProbability; p <= kMaxProbability; p += 0.01f) {
    EXPECT_NEAR(ValueToProbability(CorrespondenceCostToValue(1.f - p)), p,
                1e-4f);
  }
  EXPECT_EQ(CorrespondenceCostToValue(kMinCorrespondenceCost), 1);
  EXPECT_EQ(CorrespondenceCostToValue(kMaxCorrespondenceCost), kValueCount - 1);
  EXPECT_FLOAT_EQ(ValueToProbability(kUnknownValue), kMinProbability);
  // The update marker does not change the meaning of a value.
  const uint16_t value = CorrespondenceCostToValue(0.3f);
  EXPECT_EQ(ValueToCorrespondenceCost(value),
            ValueToCorrespondenceCost(value | kUpdateMarker));
}

TEST(ProbabilityGridTest, UnknownAndOutsideCellsAreImprobable) {
  const ProbabilityGrid grid(SmallLimits());
  EXPECT_FALSE(grid.IsKnown(Eigen::Array2i(2, 3)));
  EXPECT_FLOAT_EQ(grid.GetProbability(Eigen::Array2i(2, 3)), kMinProbability);
  EXPECT_FLOAT_EQ(grid.GetProbability(Eigen::Array2i(-1, 3)), kMinProbability);
  EXPECT_FLOAT_EQ(grid.GetProbability(Eigen::Array2i(2, 100)), kMinProbability);
}

TEST(ProbabilityGridTest, SetProbabilityClampsAndMarksKnown) {
  ProbabilityGrid grid(SmallLimits());
  grid.SetProbability(Eigen::Array2i(2, 3), 0.7f);
  EXPECT_TRUE(grid.IsKnown(Eigen::Array2i(2, 3)));
  EXPECT_NEAR(grid.GetProbability(Eigen::Array2i(2, 3)), 0.7f, 1e-4f);
  grid.SetProbability(Eigen::Array2i(4, 4), 1.f);
  EXPECT_NEAR(grid.GetProbability(Eigen::Array2i(4, 4)), kMaxProbability,
              1e-4f);
}

TEST(ProbabilityGridTest, HitAndMissUpdatesMultiplyOdds) {
  ProbabilityGrid grid(SmallLimits());
  const float hit_odds = Odds(0.55f);
  const float miss_odds = Odds(0.49f);
  const std::vector<uint16_t> hit_table =
      ComputeLookupTableToApplyOdds(hit_odds);
  const std::vector<uint16_t> miss_table =
      ComputeLookupTableToApplyOdds(miss_odds);
  const Eigen::Array2i cell(5, 5);

  // An unknown cell takes the update's probability.
  EXPECT_TRUE(grid.ApplyLookupTable(cell, hit_table));
  // A second update in the same scan is refused.
  EXPECT_FALSE(grid.ApplyLookupTable(cell, hit_table));
  grid.FinishUpdate();
  EXPECT_NEAR(grid.GetProbability(cell), 0.55f, 1e-4f);

  float expected_odds = hit_odds;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(grid.ApplyLookupTable(cell, hit_table));
    grid.FinishUpdate();
    expected_odds *= hit_odds;
  }
  EXPECT_NEAR(grid.GetProbability(cell), ProbabilityFromOdds(expected_odds),
              1e-4f);
  EXPECT_TRUE(grid.ApplyLookupTable(cell, miss_table));
  grid.FinishUpdate();
  expected_odds *= miss_odds;
  EXPECT_NEAR(grid.GetProbability(cell), ProbabilityFromOdds(expected_odds),
              1e-4f);

  // Many hits saturate at kMaxProbability.
  for (int i = 0; i < 200; ++i) {
    grid.ApplyLookupTable(cell, hit_table);
    grid.FinishUpdate();
  }
  EXPECT_NEAR(grid.GetProbability(cell), kMaxProbability, 1e-4f);
  for (int i = 0; i < 2000; ++i) {
    grid.ApplyLookupTable(cell, miss_table);
    grid.FinishUpdate();
  }
  EXPECT_NEAR(grid.GetProbability(cell), kMinProbability, 1e-4f);
}

TEST(ProbabilityGridTest, GrowsKeepingCellsInPlace) {
  ProbabilityGrid grid(SmallLimits());
  grid.SetProbability(Eigen::Array2i(1, 2), 0.8f);
  const Eigen::Vector2f center = grid.limits().GetCellCenter({1, 2});
  const Eigen::Array2i offset = grid.GrowLimits(Eigen::Vector2f(-3.f, 4.5f));
  EXPECT_GT(offset.x(), 0);
  EXPECT_GT(offset.y(), 0);
  EXPECT_TRUE(grid.limits().Contains(
      grid.limits().GetCellIndex(Eigen::Vector2f(-3.f, 4.5f))));
  const Eigen::Array2i moved = grid.limits().GetCellIndex(center);
  EXPECT_TRUE((moved == Eigen::Array2i(1, 2) + offset).all());
  EXPECT_NEAR(grid.GetProbability(moved), 0.8f, 1e-4f);
  EXPECT_NEAR(grid.limits().resolution(), 0.1, 1e-12);
}

TEST(ProbabilityGridTest, GrownCellLimitsAreWhatGrowLimitsMakes) {
  for (const auto& [min, max] :
       std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>>{
           {{0.1f, 0.1f}, {0.2f, 0.2f}},      // inside: unchanged
           {{-3.f, 0.1f}, {0.2f, 4.5f}},      // both sides
           {{0.1f, 0.1f}, {250.f, 0.2f}}}) {  // far in x only
    ProbabilityGrid grid(SmallLimits());
    const CellLimits predicted = grid.GrownCellLimits(min, max);
    grid.GrowLimits(min);
    grid.GrowLimits(max);
    EXPECT_EQ(predicted.num_x_cells, grid.limits().cell_limits().num_x_cells)
        << max.transpose();
    EXPECT_EQ(predicted.num_y_cells, grid.limits().cell_limits().num_y_cells)
        << max.transpose();
  }
  const ProbabilityGrid grid(SmallLimits());
  EXPECT_EQ(grid.GrownCellLimits({0.1f, 0.1f}, {0.2f, 0.2f}).num_x_cells,
            grid.limits().cell_limits().num_x_cells);
  // A pose 1e6 m off asks for a grid far larger than memory, without
  // allocating it.
  EXPECT_GT(grid.GrownCellLimits({0.1f, 0.1f}, {1e6f, 0.2f}).num_x_cells, 1e7);
}

TEST(ProbabilityGridTest, SetProbabilityOutsideGrows) {
  ProbabilityGrid grid(SmallLimits());
  grid.SetProbability(Eigen::Array2i(-5, 12), 0.6f);
  const Eigen::Vector2f point(-0.45f, 1.25f);  // centre of the old (-5, 12)
  EXPECT_NEAR(grid.GetProbability(grid.limits().GetCellIndex(point)), 0.6f,
              1e-4f);
}

TEST(ProbabilityGridTest, CroppedLimitsAndGrid) {
  ProbabilityGrid grid(SmallLimits());
  Eigen::Array2i offset;
  CellLimits limits;
  grid.ComputeCroppedLimits(&offset, &limits);
  EXPECT_EQ(limits.num_x_cells, 0);
  grid.SetProbability(Eigen::Array2i(2, 3), 0.7f);
  grid.SetProbability(Eigen::Array2i(6, 4), 0.3f);
  grid.ComputeCroppedLimits(&offset, &limits);
  EXPECT_TRUE((offset == Eigen::Array2i(2, 3)).all());
  EXPECT_EQ(limits.num_x_cells, 5);
  EXPECT_EQ(limits.num_y_cells, 2);

  const ProbabilityGrid cropped = grid.ComputeCroppedGrid();
  EXPECT_EQ(cropped.limits().cell_limits().num_x_cells, 5);
  const Eigen::Vector2f p = grid.limits().GetCellCenter({6, 4});
  EXPECT_NEAR(cropped.GetProbability(cropped.limits().GetCellIndex(p)), 0.3f,
              1e-4f);
  EXPECT_FALSE(cropped.IsKnown(Eigen::Array2i(1, 1)));
}

TEST(ProbabilityGridTest, ProtoRoundTrip) {
  ProbabilityGrid grid(SmallLimits());
  grid.SetProbability(Eigen::Array2i(2, 3), 0.7f);
  grid.SetProbability(Eigen::Array2i(9, 9), 0.2f);
  const absl::StatusOr<ProbabilityGrid> restored =
      ProbabilityGrid::FromProto(grid.ToProto());
  ASSERT_TRUE(restored.ok()) << restored.status();
  EXPECT_EQ(restored->correspondence_cost_cells(),
            grid.correspondence_cost_cells());
  EXPECT_EQ(restored->limits().max(), grid.limits().max());
  Eigen::Array2i offset;
  CellLimits limits;
  restored->ComputeCroppedLimits(&offset, &limits);
  EXPECT_TRUE((offset == Eigen::Array2i(2, 3)).all());
  EXPECT_EQ(limits.num_x_cells, 8);
  EXPECT_EQ(limits.num_y_cells, 7);
}

TEST(ProbabilityGridTest, FromProtoRejectsDamagedData) {
  ProbabilityGrid grid(SmallLimits());
  proto::ProbabilityGrid2D proto = grid.ToProto();
  proto.mutable_cells()->RemoveLast();
  absl::StatusOr<ProbabilityGrid> result = ProbabilityGrid::FromProto(proto);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("expected 100 values"),
            std::string::npos)
      << result.status();

  proto = grid.ToProto();
  proto.set_cells(42, 40000);
  result = ProbabilityGrid::FromProto(proto);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("cells[42] (cell 2, 4)"),
            std::string::npos)
      << result.status();
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
