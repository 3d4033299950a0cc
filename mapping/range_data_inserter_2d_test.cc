#include "mapping/range_data_inserter_2d.h"

#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "gtest/gtest.h"
#include "mapping/probability_grid.h"
#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace {

proto::RangeDataInserterOptions2D Options() {
  proto::RangeDataInserterOptions2D options;
  options.set_hit_probability(0.7);
  options.set_miss_probability(0.4);
  options.set_insert_free_space(true);
  return options;
}

ProbabilityGrid MakeGrid() {
  return ProbabilityGrid(
      MapLimits(0.1, Eigen::Vector2d(1., 1.), CellLimits{20, 20}));
}

std::vector<std::tuple<int, int>> Ray(const MapLimits& limits,
                                      const Eigen::Vector2f& begin,
                                      const Eigen::Vector2f& end,
                                      bool include_end) {
  std::vector<std::tuple<int, int>> cells;
  CastRay(limits, begin, end, include_end,
          [&](const Eigen::Array2i& c) { cells.emplace_back(c.x(), c.y()); });
  return cells;
}

TEST(CastRayTest, VisitsEveryCrossedCellOnce) {
  const MapLimits limits(1., Eigen::Vector2d(10., 10.), CellLimits{10, 10});
  // Axis-aligned.
  EXPECT_EQ(Ray(limits, {0.5f, 0.5f}, {3.5f, 0.5f}, false),
            (std::vector<std::tuple<int, int>>{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(Ray(limits, {0.5f, 0.5f}, {3.5f, 0.5f}, true).size(), 4u);
  // Diagonal, slightly off the corners: a 4-connected staircase.
  EXPECT_EQ(Ray(limits, {0.5f, 0.6f}, {2.5f, 2.4f}, true),
            (std::vector<std::tuple<int, int>>{
                {0, 0}, {0, 1}, {1, 1}, {2, 1}, {2, 2}}));
  // Backwards with a shallow slope: each crossed cell, no more.
  const auto cells = Ray(limits, {7.9f, 5.2f}, {1.1f, 6.7f}, true);
  EXPECT_EQ(cells.front(), (std::make_tuple(7, 5)));
  EXPECT_EQ(cells.back(), (std::make_tuple(1, 6)));
  EXPECT_EQ(cells.size(), 8u);  // 6 steps in x, 1 in y, plus the start
  const std::set<std::tuple<int, int>> unique(cells.begin(), cells.end());
  EXPECT_EQ(unique.size(), cells.size());
  // Within one cell.
  EXPECT_TRUE(Ray(limits, {0.2f, 0.2f}, {0.7f, 0.8f}, false).empty());
}

// ApplyAlongRay gives the cells and the known-cells box that ApplyLookupTable
// on every cell CastRay visits gives, over rays in all directions that cross
// one another within a scan (cells updated twice are skipped).
TEST(CastRayTest, ApplyAlongRayMatchesApplyLookupTablePerCell) {
  const MapLimits limits(0.05, Eigen::Vector2d(5., 5.), CellLimits{200, 200});
  const std::vector<uint16_t> table =
      ComputeLookupTableToApplyOdds(Odds(0.45f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-4.9f, 4.9f);
  ProbabilityGrid per_cell(limits);
  ProbabilityGrid along_ray(limits);
  for (int scan = 0; scan < 20; ++scan) {
    const Eigen::Vector2f origin(coordinate(rng), coordinate(rng));
    for (int beam = 0; beam < 50; ++beam) {
      const Eigen::Vector2f end(coordinate(rng), coordinate(rng));
      const bool include_end = beam % 2 == 0;
      CastRay(limits, origin, end, include_end,
              [&](const Eigen::Array2i& cell) {
                per_cell.ApplyLookupTable(cell, table);
              });
      ApplyAlongRay(origin, end, include_end, table, &along_ray);
    }
    per_cell.FinishUpdate();
    along_ray.FinishUpdate();
  }
  ASSERT_TRUE(per_cell.correspondence_cost_cells() ==
              along_ray.correspondence_cost_cells());
  Eigen::Array2i offset_per_cell, offset_along_ray;
  CellLimits limits_per_cell, limits_along_ray;
  per_cell.ComputeCroppedLimits(&offset_per_cell, &limits_per_cell);
  along_ray.ComputeCroppedLimits(&offset_along_ray, &limits_along_ray);
  EXPECT_EQ(offset_per_cell.x(), offset_along_ray.x());
  EXPECT_EQ(offset_per_cell.y(), offset_along_ray.y());
  EXPECT_EQ(limits_per_cell.num_x_cells, limits_along_ray.num_x_cells);
  EXPECT_EQ(limits_per_cell.num_y_cells, limits_along_ray.num_y_cells);
  // A single short ray: the box is exactly its cells.
  ProbabilityGrid one_ray(limits);
  ApplyAlongRay(Eigen::Vector2f(0.01f, 0.01f), Eigen::Vector2f(0.32f, 0.12f),
                /*include_end=*/false, table, &one_ray);
  one_ray.FinishUpdate();
  Eigen::Array2i offset;
  CellLimits box;
  one_ray.ComputeCroppedLimits(&offset, &box);
  int num_known = 0;
  for (const uint16_t value : one_ray.correspondence_cost_cells()) {
    if (value != kUnknownValue) ++num_known;
  }
  EXPECT_EQ(num_known, 8);  // 6 steps in x, 2 in y, the end cell left out
  EXPECT_EQ(box.num_x_cells, 6);
  EXPECT_EQ(box.num_y_cells, 3);
}

TEST(RangeDataInserter2DTest, HitIsProbableAndBeamIsFree) {
  const ProbabilityGridRangeDataInserter2D inserter(Options());
  ProbabilityGrid grid = MakeGrid();
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(0.05f, 0.05f, 0.f);
  range_data.returns = {Eigen::Vector3f(1.55f, 0.05f, 0.f),
                        Eigen::Vector3f(0.05f, 0.95f, 0.f)};
  range_data.misses = {Eigen::Vector3f(-0.95f, 0.05f, 0.f)};
  inserter.Insert(range_data, &grid);
  const MapLimits& limits = grid.limits();
  const auto probability = [&](float x, float y) {
    return grid.GetProbability(limits.GetCellIndex(Eigen::Vector2f(x, y)));
  };
  EXPECT_NEAR(probability(1.55f, 0.05f), 0.7f, 1e-3f);
  EXPECT_NEAR(probability(0.05f, 0.95f), 0.7f, 1e-3f);
  for (float x = 0.05f; x < 1.5f; x += 0.1f) {
    EXPECT_NEAR(probability(x, 0.05f), 0.4f, 1e-3f) << x;
  }
  for (float x = -0.95f; x < 0.f; x += 0.1f) {
    EXPECT_NEAR(probability(x, 0.05f), 0.4f, 1e-3f) << x;
  }
  // Off the beams: unknown.
  EXPECT_FALSE(grid.IsKnown(limits.GetCellIndex(Eigen::Vector2f(0.5f, 0.5f))));
  // The origin cell is crossed by three beams but updated once.
  EXPECT_NEAR(probability(0.05f, 0.05f), 0.4f, 1e-3f);
  // The grid grew to hold the miss (starts at x = -1).
  EXPECT_LT(limits.min().x(), -0.95);
}

TEST(RangeDataInserter2DTest, FreeSpaceOnlyWhereTheBeamRunsNearTheLaserHeight) {
  proto::RangeDataInserterOptions2D options = Options();
  options.set_free_space_max_height_offset(0.1);
  const ProbabilityGridRangeDataInserter2D inserter(options);
  ProbabilityGrid grid = MakeGrid();
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(0.05f, 0.05f, 0.f);
  // Along +x a beam ending 0.4 m below the laser plane: free for the first
  // quarter (0.1 / 0.4) of its 1.6 m. Along +y one within the band: free.
  range_data.returns = {Eigen::Vector3f(1.65f, 0.05f, 0.f),
                        Eigen::Vector3f(0.05f, 0.95f, 0.f)};
  range_data.return_heights = {-0.4f, 0.05f};
  inserter.Insert(range_data, &grid);
  const MapLimits& limits = grid.limits();
  const auto cell = [&](float x, float y) {
    return limits.GetCellIndex(Eigen::Vector2f(x, y));
  };
  EXPECT_NEAR(grid.GetProbability(cell(1.65f, 0.05f)), 0.7f, 1e-3f);
  for (float x = 0.05f; x < 0.4f; x += 0.1f) {
    EXPECT_NEAR(grid.GetProbability(cell(x, 0.05f)), 0.4f, 1e-3f) << x;
  }
  for (float x = 0.55f; x < 1.6f; x += 0.1f) {
    EXPECT_FALSE(grid.IsKnown(cell(x, 0.05f))) << x;
  }
  for (float y = 0.15f; y < 0.9f; y += 0.1f) {
    EXPECT_NEAR(grid.GetProbability(cell(0.05f, y)), 0.4f, 1e-3f) << y;
  }
}

TEST(RangeDataInserter2DTest, HitWinsOverFreeSpaceOfTheSameScan) {
  const ProbabilityGridRangeDataInserter2D inserter(Options());
  ProbabilityGrid grid = MakeGrid();
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(0.05f, 0.05f, 0.f);
  // The second beam passes through the first one's hit cell.
  range_data.returns = {Eigen::Vector3f(0.55f, 0.05f, 0.f),
                        Eigen::Vector3f(1.05f, 0.05f, 0.f)};
  inserter.Insert(range_data, &grid);
  EXPECT_NEAR(grid.GetProbability(grid.limits().GetCellIndex({0.55f, 0.05f})),
              0.7f, 1e-3f);
}

TEST(RangeDataInserter2DTest, GridBeyondTheMaxSideIsLeftUnchanged) {
  const ProbabilityGridRangeDataInserter2D inserter(Options());
  ProbabilityGrid grid = MakeGrid();  // 20 x 20 cells
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(0.05f, 0.05f, 0.f);
  range_data.returns = {Eigen::Vector3f(3.05f, 0.05f, 0.f)};  // needs 80
  const std::vector<uint16_t> before = grid.correspondence_cost_cells();
  EXPECT_FALSE(inserter.Insert(range_data, /*max_side_in_cells=*/40, &grid));
  EXPECT_EQ(grid.limits().cell_limits().num_x_cells, 20);
  EXPECT_EQ(grid.correspondence_cost_cells(), before);
  EXPECT_TRUE(inserter.Insert(range_data, /*max_side_in_cells=*/80, &grid));
  EXPECT_EQ(grid.limits().cell_limits().num_x_cells, 80);
  EXPECT_NEAR(grid.GetProbability(grid.limits().GetCellIndex({3.05f, 0.05f})),
              0.7f, 1e-3f);
}

TEST(RangeDataInserter2DTest, RepeatedScansAccumulateAndNoFreeSpaceOption) {
  proto::RangeDataInserterOptions2D options = Options();
  options.set_insert_free_space(false);
  const ProbabilityGridRangeDataInserter2D inserter(options);
  ProbabilityGrid grid = MakeGrid();
  sensor::RangeData range_data;
  range_data.returns = {Eigen::Vector3f(0.55f, 0.05f, 0.f),
                        Eigen::Vector3f(std::nanf(""), 0.f, 0.f)};
  inserter.Insert(range_data, &grid);
  inserter.Insert(range_data, &grid);
  EXPECT_NEAR(grid.GetProbability(grid.limits().GetCellIndex({0.55f, 0.05f})),
              ProbabilityFromOdds(Odds(0.7f) * Odds(0.7f)), 1e-3f);
  EXPECT_FALSE(grid.IsKnown(grid.limits().GetCellIndex({0.25f, 0.05f})));
}

TEST(RangeDataInserter2DTest, ValidatesOptions) {
  proto::RangeDataInserterOptions2D options = Options();
  EXPECT_TRUE(ValidateRangeDataInserterOptions(options).ok());
  options.set_hit_probability(0.4);
  EXPECT_NE(ValidateRangeDataInserterOptions(options).message().find(
                "hit_probability"),
            std::string::npos);
  options = Options();
  options.set_miss_probability(0.6);
  EXPECT_NE(ValidateRangeDataInserterOptions(options).message().find(
                "miss_probability"),
            std::string::npos);
  options = Options();
  options.set_free_space_max_height_offset(-0.1);
  EXPECT_NE(ValidateRangeDataInserterOptions(options).message().find(
                "free_space_max_height_offset"),
            std::string::npos);
  options = Options();
  options.set_max_surface_gap(std::nan(""));
  EXPECT_NE(ValidateRangeDataInserterOptions(options).message().find(
                "max_surface_gap"),
            std::string::npos);
}

// A wall along y = 1.55 seen at a grazing angle: returns 0.3 m apart, with
// unknown cells between them unless the gap option joins them.
TEST(RangeDataInserter2DTest, SurfaceGapJoinsConsecutiveReturnsOnly) {
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(0.05f, 0.05f, 0.f);
  for (const float x : {0.35f, 0.65f, 0.95f, 1.85f}) {
    range_data.returns.emplace_back(x, 1.55f, 0.f);
  }
  for (const double gap : {0., 0.35}) {
    proto::RangeDataInserterOptions2D options = Options();
    options.set_insert_free_space(false);
    options.set_max_surface_gap(gap);
    ProbabilityGrid grid = MakeGrid();
    ProbabilityGridRangeDataInserter2D(options).Insert(range_data, &grid);
    const auto cell = [&](float x) {
      return grid.limits().GetCellIndex(Eigen::Vector2f(x, 1.55f));
    };
    for (const float x : {0.35f, 0.65f, 0.95f, 1.85f}) {
      EXPECT_NEAR(grid.GetProbability(cell(x)), 0.7f, 1e-3f) << x;
    }
    // Between the first three returns: hits (once each) only with the gap.
    for (const float x : {0.45f, 0.55f, 0.75f, 0.85f}) {
      if (gap > 0.) {
        EXPECT_NEAR(grid.GetProbability(cell(x)), 0.7f, 1e-3f) << x;
      } else {
        EXPECT_FALSE(grid.IsKnown(cell(x))) << x;
      }
    }
    // 0.9 m from the third to the fourth return: a different surface.
    for (const float x : {1.05f, 1.45f, 1.75f}) {
      EXPECT_FALSE(grid.IsKnown(cell(x))) << gap << " " << x;
    }
  }
}

// A wall along y = 0.55 seen from the origin at a grazing angle by beams
// 0.02 rad apart: consecutive returns 1-3 m apart.
sensor::RangeData GrazingWall(const float beam_angle_step) {
  sensor::RangeData range_data;
  range_data.beam_angle_step = beam_angle_step;
  for (const float angle : {0.05f, 0.07f, 0.09f, 0.11f}) {
    range_data.returns.emplace_back(0.55f / std::tan(angle), 0.55f, 0.f);
  }
  return range_data;
}

bool IsHitAt(const ProbabilityGrid& grid, const float x) {
  const Eigen::Array2i cell =
      grid.limits().GetCellIndex(Eigen::Vector2f(x, 0.55f));
  return grid.IsKnown(cell) && grid.GetProbability(cell) > 0.5f;
}

ProbabilityGrid InsertWithSurfaceGap(const sensor::RangeData& range_data) {
  proto::RangeDataInserterOptions2D options = Options();
  options.set_insert_free_space(false);
  options.set_max_surface_gap(0.35);
  ProbabilityGrid grid = MakeGrid();
  ProbabilityGridRangeDataInserter2D(options).Insert(range_data, &grid);
  return grid;
}

TEST(RangeDataInserter2DTest, StraightWallIsFilledBetweenNeighbouringBeams) {
  const sensor::RangeData wall = GrazingWall(0.02f);
  // Returns 0 to 3 at x = 10.99, 7.84, 6.10, 4.98.
  const ProbabilityGrid grid = InsertWithSurfaceGap(wall);
  // Between returns 1 and 2, which have a neighbour on the line either side.
  for (const float x : {6.35f, 6.95f, 7.55f})
    EXPECT_TRUE(IsHitAt(grid, x)) << x;
  // The end pairs have a neighbour on one side only.
  for (const float x : {5.45f, 9.05f}) EXPECT_FALSE(IsHitAt(grid, x)) << x;
  // Without the beams' step the test cannot tell the beams were neighbours.
  EXPECT_FALSE(IsHitAt(InsertWithSurfaceGap(GrazingWall(0.f)), 6.95f));
  // With a step of 0.01 rad a beam between returns 1 and 2 saw nothing on
  // the wall (a doorway).
  EXPECT_FALSE(IsHitAt(InsertWithSurfaceGap(GrazingWall(0.01f)), 6.95f));
}

TEST(RangeDataInserter2DTest, EdgeInFrontOfAWallIsNotFilled) {
  sensor::RangeData range_data = GrazingWall(0.02f);
  // The last beam ends on a post 0.3 m in front of the wall.
  range_data.returns.back() =
      Eigen::Vector3f(0.25f / std::tan(0.11f), 0.25f, 0.f);
  EXPECT_FALSE(IsHitAt(InsertWithSurfaceGap(range_data), 6.95f));
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
