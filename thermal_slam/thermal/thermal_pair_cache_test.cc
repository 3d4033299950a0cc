#include "thermal_slam/thermal/thermal_pair_cache.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

const ThermalPairCache::Key kPair{mapping::NodeId{0, 3}, mapping::NodeId{0, 9}};

std::vector<ThermalCorrespondence> SomeCorrespondences() {
  // Points and temperatures a float holds exactly, as the clouds' own are,
  // and a gradient that it does not.
  return {ThermalCorrespondence{Eigen::Vector3d(1.5, -2.25, 0.75), 21.5,
                                Eigen::Vector3d(1.25, -2.5, 0.75),
                                Eigen::Vector2d(0., 1.),
                                Eigen::Vector3d(0.1, -0.2, 1. / 3.), 21.75},
          ThermalCorrespondence{Eigen::Vector3d(3., 0.5, 2.), 18.,
                                Eigen::Vector3d(3., 0.5, 2.0625),
                                Eigen::Vector2d(-1., 0.),
                                Eigen::Vector3d::Zero(), 18.5}};
}

TEST(ThermalPairCacheTest, GivesBackWhatWasStored) {
  ThermalPairCache cache(0.02, 0.0035);
  const std::vector<ThermalCorrespondence> stored = SomeCorrespondences();
  cache.Store(kPair, common::Rigid2d({1., 0.}, 0.), stored);
  const std::vector<ThermalCorrespondence> got = cache.Get(kPair);
  ASSERT_EQ(got.size(), stored.size());
  for (size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].a, stored[k].a);
    EXPECT_EQ(got[k].temperature_a, stored[k].temperature_a);
    EXPECT_EQ(got[k].b, stored[k].b);
    EXPECT_EQ(got[k].normal_b, stored[k].normal_b);
    EXPECT_EQ(got[k].temperature_b, stored[k].temperature_b);
    EXPECT_EQ(got[k].gradient_b, stored[k].gradient_b);
  }
}

TEST(ThermalPairCacheTest, ReusesOnlyWhileThePairHasNotMoved) {
  ThermalPairCache cache(0.02, 0.0035);
  const common::Rigid2d found({1., 0.}, 0.1);
  EXPECT_FALSE(cache.Reuse(kPair, found));  // never searched
  cache.Store(kPair, found, SomeCorrespondences());
  cache.Commit();
  EXPECT_EQ(cache.num_pairs(), 1u);
  // 1 cm and 0.1 degrees later: the same points.
  const common::Rigid2d settled = found * common::Rigid2d({0.01, 0.}, 0.0017);
  EXPECT_TRUE(cache.Reuse(kPair, settled));
  EXPECT_EQ(cache.Get(kPair).size(), 2u);
  cache.Commit();
  // Compared with where they were found, not with the last reuse: 1.5 cm
  // from 'found' is still within, 3 cm is not; nor is 0.3 degrees.
  EXPECT_TRUE(cache.Reuse(kPair, found * common::Rigid2d({0.015, 0.}, 0.)));
  cache.Commit();
  EXPECT_FALSE(cache.Reuse(kPair, found * common::Rigid2d({0.03, 0.}, 0.)));
  EXPECT_FALSE(cache.Reuse(kPair, found * common::Rigid2d({0., 0.}, 0.0052)));
}

TEST(ThermalPairCacheTest, ForgetsPairsLeftOutOfAnOptimisation) {
  ThermalPairCache cache(0.02, 0.0035);
  const common::Rigid2d pose({1., 0.}, 0.);
  cache.Store(kPair, pose, SomeCorrespondences());
  cache.Commit();
  cache.Commit();  // an optimisation without this pair
  EXPECT_EQ(cache.num_pairs(), 0u);
  EXPECT_FALSE(cache.Reuse(kPair, pose));
}

TEST(ThermalPairCacheTest, ZeroThresholdsNeverReuse) {
  ThermalPairCache cache(0., 0.);
  EXPECT_FALSE(cache.reuse_enabled());
  const common::Rigid2d pose({1., 0.}, 0.);
  cache.Store(kPair, pose, SomeCorrespondences());
  cache.Commit();
  EXPECT_FALSE(cache.Reuse(kPair, pose));
}

TEST(ThermalPairCacheTest, ClearForgetsEverything) {
  ThermalPairCache cache(0.02, 0.0035);
  const common::Rigid2d pose({1., 0.}, 0.);
  cache.Store(kPair, pose, SomeCorrespondences());
  cache.Commit();
  EXPECT_GT(cache.num_bytes(), 0);
  cache.Clear();
  EXPECT_EQ(cache.num_pairs(), 0u);
  EXPECT_EQ(cache.num_bytes(), 0);
  EXPECT_FALSE(cache.Reuse(kPair, pose));
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
