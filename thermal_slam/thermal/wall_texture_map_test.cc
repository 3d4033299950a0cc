#include "thermal_slam/thermal/wall_texture_map.h"

#include <cmath>
#include <optional>
#include <vector>

#include "gtest/gtest.h"
#include "thermal_slam/thermal/wall_texture_map_for_testing.h"

namespace thermal_slam {
namespace thermal {
namespace {

TEST(WallTextureMapTest, AveragesEachVoxel) {
  WallTextureMap map(0.1, 1000);
  map.Insert({{Eigen::Vector3f(0.05f, 0.05f, 0.05f), 20.f},
              {Eigen::Vector3f(0.06f, 0.04f, 0.02f), 22.f}},
             1.);
  EXPECT_EQ(map.num_voxels(), 1);
  // At the voxel's centre its own mean; far from any voxel nothing.
  ASSERT_TRUE(map.Lookup(Eigen::Vector3f(0.05f, 0.05f, 0.05f)).has_value());
  EXPECT_FLOAT_EQ(*map.Lookup(Eigen::Vector3f(0.05f, 0.05f, 0.05f)), 21.f);
  EXPECT_FALSE(map.Lookup(Eigen::Vector3f(1.f, 1.f, 0.05f)).has_value());
  // Another layer is another voxel.
  EXPECT_FALSE(map.Lookup(Eigen::Vector3f(0.05f, 0.05f, 0.15f)).has_value());
}

TEST(WallTextureMapTest, InterpolatesAlongAWallOneVoxelThick) {
  // A wall along x in the voxel row 0 <= y < 0.1, 10 degC per metre.
  WallTextureMap map(0.1, 1000);
  std::vector<TexturePoint> wall;
  for (int i = 0; i < 20; ++i) {
    const float x = 0.05f + 0.1f * i;
    wall.push_back({Eigen::Vector3f(x, 0.05f, 0.5f), 10.f * x});
  }
  map.Insert(wall, 1.);
  // Between two voxel centres, and off the row's centre line: the row's
  // values, linear along x.
  ASSERT_TRUE(map.Lookup(Eigen::Vector3f(0.52f, 0.02f, 0.5f)).has_value());
  EXPECT_NEAR(*map.Lookup(Eigen::Vector3f(0.52f, 0.02f, 0.5f)), 5.2f, 1e-4);
  EXPECT_NEAR(*map.Lookup(Eigen::Vector3f(0.52f, 0.08f, 0.5f)), 5.2f, 1e-4);
  // Mostly beyond the wall's end: too little weight.
  EXPECT_FALSE(map.Lookup(Eigen::Vector3f(2.08f, 0.05f, 0.5f)).has_value());
}

TEST(WallTextureMapTest, LookupAtOffsetsGivesLookupsValues) {
  // A diagonal wall with a gap, looked up along it past both ends.
  WallTextureMap map(0.02, 100000);
  std::vector<TexturePoint> wall;
  for (int i = 0; i < 200; ++i) {
    if (i > 80 && i < 90) continue;
    const float t = 0.01f * i;
    wall.push_back({Eigen::Vector3f(t, 0.5f * t, 0.3f), 20.f + std::sin(t)});
  }
  map.Insert(wall, 1.);
  std::vector<Eigen::Vector3f> offsets;
  for (int k = -40; k <= 40; ++k) {
    offsets.emplace_back(0.013f * k, 0.0065f * k, 0.f);
  }
  int num_found = 0;
  for (const Eigen::Vector3f& position :
       {Eigen::Vector3f(0.2f, 0.1f, 0.31f), Eigen::Vector3f(0.85f, 0.43f, 0.3f),
        Eigen::Vector3f(1.9f, 0.95f, 0.3f)}) {
    std::vector<std::optional<float>> values;
    map.LookupAtOffsets(position, offsets, &values);
    ASSERT_EQ(values.size(), offsets.size());
    for (size_t k = 0; k < offsets.size(); ++k) {
      const std::optional<float> expected = map.Lookup(position + offsets[k]);
      ASSERT_EQ(values[k].has_value(), expected.has_value()) << k;
      if (expected.has_value()) {
        EXPECT_EQ(*values[k], *expected) << k;
        ++num_found;
      }
    }
  }
  // Both found and missing values were compared.
  EXPECT_GT(num_found, 50);
  EXPECT_LT(num_found, 3 * static_cast<int>(offsets.size()));
}

TEST(WallTextureMapTest, GradientIsTheNumericalDerivative) {
  // A diagonal wall two voxels thick with a ragged edge, so that the
  // renormalisation over the voxels present takes part.
  const double voxel = 0.02;
  WallTextureMap map(voxel, 100000);
  std::vector<TexturePoint> wall;
  for (int i = 0; i < 400; ++i) {
    const float t = 0.005f * i;
    for (const float across : {0.f, 0.013f, 0.027f * (i % 3 == 0)}) {
      const Eigen::Vector3f position(t, 0.6f * t + across, 0.31f);
      wall.push_back({position, 20.f + std::sin(9.f * t) + 3.f * across});
    }
  }
  map.Insert(wall, 1.);
  const double h = 1e-4;
  int num_checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const float t = 0.00097f * i;
    const Eigen::Vector3f position(t, 0.6f * t + 0.011f * std::sin(7.f * t),
                                   0.31f);
    if (!testing::InsideAnInterpolationCell(position.head<2>(), voxel,
                                            2. * h)) {
      continue;
    }
    const std::optional<WallTextureMap::ValueAndGradient> found =
        map.LookupWithGradient(position);
    ASSERT_EQ(found.has_value(), map.Lookup(position).has_value()) << i;
    if (!found.has_value()) continue;
    EXPECT_EQ(found->value, *map.Lookup(position)) << i;
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::Vector3f delta = Eigen::Vector3f::Zero();
      delta[axis] = static_cast<float>(h);
      const std::optional<float> ahead = map.Lookup(position + delta);
      const std::optional<float> behind = map.Lookup(position - delta);
      // At the edge of the voxels' weight the value ends.
      if (!ahead.has_value() || !behind.has_value()) continue;
      const double numerical = (*ahead - *behind) / (2. * h);
      // float values over 2 h: ~1e-6 degC / 2e-4 m of rounding.
      EXPECT_NEAR(found->gradient[axis], numerical, 0.05) << i << " " << axis;
      ++num_checked;
    }
  }
  EXPECT_GT(num_checked, 2000);
}

TEST(WallTextureMapTest, ForgetsTheOldestHalfBeyondItsSize) {
  WallTextureMap map(0.1, 10);
  for (int i = 0; i < 11; ++i) {
    map.Insert({{Eigen::Vector3f(0.05f + i, 0.05f, 0.05f), 20.f}},
               static_cast<double>(i));
  }
  EXPECT_LE(map.num_voxels(), 6);
  EXPECT_FALSE(map.Lookup(Eigen::Vector3f(0.05f, 0.05f, 0.05f)).has_value());
  EXPECT_TRUE(map.Lookup(Eigen::Vector3f(10.05f, 0.05f, 0.05f)).has_value());
}

TEST(WallTextureMapTest, ForgetsWhatWasLastSeenBeforeATime) {
  WallTextureMap map(0.1, 100);
  map.Insert({{Eigen::Vector3f(0.05f, 0.05f, 0.05f), 20.f},
              {Eigen::Vector3f(1.05f, 0.05f, 0.05f), 21.f}},
             1.);
  // Seen again later: kept.
  map.Insert({{Eigen::Vector3f(1.05f, 0.05f, 0.05f), 21.f}}, 5.);
  map.ForgetSeenBefore(3.);
  EXPECT_EQ(map.num_voxels(), 1);
  EXPECT_FALSE(map.Lookup(Eigen::Vector3f(0.05f, 0.05f, 0.05f)).has_value());
  EXPECT_TRUE(map.Lookup(Eigen::Vector3f(1.05f, 0.05f, 0.05f)).has_value());
}

TEST(WallTextureMapTest, SkipsPointsThatAreNotFinite) {
  WallTextureMap map(0.1, 10);
  map.Insert({{Eigen::Vector3f(0.05f, 0.05f, 0.05f), NAN},
              {Eigen::Vector3f(NAN, 0.05f, 0.05f), 20.f}},
             1.);
  EXPECT_EQ(map.num_voxels(), 0);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
