#include "thermal_slam/thermal/frame_offsets.h"

#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr double kVoxelSize = 0.05;
constexpr double kReferenceRange = 4.;
constexpr double kFramePeriod = 0.2;  // s, a Lepton's ~9 Hz as nodes take it

// A textured wall (the plane y = 2) whose temperature varies along x and z.
double WallTemperature(double x, double z) {
  return 20. + 2. * std::sin(1.3 * x) + 0.7 * std::cos(2.1 * z + 0.4 * x);
}

// Frame i sees the wall over x in [0.05 i, 0.05 i + 3] (the camera moves
// 5 cm per frame), heights 0-2 m, every 2.5 cm, reading the wall plus
// 'offset' plus noise of 'noise' degC.
ThermalCloud Frame(int i, double offset, double noise, std::mt19937* random) {
  std::normal_distribution<double> gaussian(0., noise);
  ThermalCloud cloud;
  cloud.node_time = cloud.image_time =
      common::TimeFromSeconds(1.7e9 + i * kFramePeriod);
  // Off the voxels' faces (a point on one could fall either side once
  // transformed).
  for (double x = 0.05 * i + 0.0125; x < 0.05 * i + 3.; x += 0.025) {
    for (double z = 0.0125; z < 2.; z += 0.025) {
      ThermalPoint point;
      point.position = Eigen::Vector3f(x, 2.01f, z);
      point.normal = Eigen::Vector2f(0.f, -1.f);
      point.temperature = static_cast<float>(WallTemperature(x, z) + offset +
                                             gaussian(*random));
      point.range = 2.f;
      point.incidence = 0.f;
      point.footprint = 0.005f;
      point.column = 0;
      cloud.points.push_back(point);
    }
  }
  return cloud;
}

// Every voxel of the wall above.
absl::flat_hash_set<FrameOffsetEstimator::Voxel> WallVoxels() {
  absl::flat_hash_set<FrameOffsetEstimator::Voxel> voxels;
  const int y = static_cast<int>(std::floor(2.01 / kVoxelSize));
  for (int x = -10; x < 3000; ++x) {
    for (int z = 0; z < 41; ++z) {
      for (int dy = -1; dy <= 1; ++dy) voxels.insert({x, y + dy, z});
    }
  }
  return voxels;
}

std::vector<double> Estimate(const std::vector<double>& true_offsets,
                             double noise, FrameOffsetStatistics* statistics) {
  std::mt19937 random(42);
  FrameOffsetEstimator estimator(kVoxelSize, kReferenceRange, WallVoxels());
  for (size_t i = 0; i < true_offsets.size(); ++i) {
    estimator.AddCloud(Frame(i, true_offsets[i], noise, &random),
                       common::Rigid3d::Identity());
  }
  return estimator.Solve(statistics);
}

double Mean(const std::vector<double>& values) {
  double sum = 0.;
  for (double value : values) sum += value;
  return sum / values.size();
}

TEST(FrameOffsetEstimatorTest, RecoversDriftAndFlatFieldSteps) {
  // Five minutes of a Lepton-class camera, 3 degC off, drifting 0.5 degC per
  // 10 min, whose flat-field corrections step by +0.3 and -0.25 degC: the
  // drift and the steps come back up to the common constant, except for a
  // few seconds around each step.
  std::vector<double> truth;
  for (int i = 0; i < 1500; ++i) {
    const double t = i * kFramePeriod;
    truth.push_back(3. + 0.5 * t / 600. + (t >= 100. ? 0.3 : 0.) +
                    (t >= 200. ? -0.25 : 0.));
  }
  FrameOffsetStatistics statistics;
  const std::vector<double> offsets = Estimate(truth, 0.05, &statistics);
  ASSERT_EQ(offsets.size(), truth.size());
  EXPECT_NEAR(Mean(offsets), 0., 1e-9);
  // Measured against the camera's truth (up to its mean): the part of the
  // relative error that the offsets leave, overall and away from the steps.
  const double truth_mean = Mean(truth);
  double error_squared = 0., truth_squared = 0., worst_off_step = 0.;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double t = i * kFramePeriod;
    const double error = offsets[i] - (truth[i] - truth_mean);
    error_squared += error * error;
    truth_squared += (truth[i] - truth_mean) * (truth[i] - truth_mean);
    if (std::abs(t - 100.) > 10. && std::abs(t - 200.) > 10.) {
      worst_off_step = std::max(worst_off_step, std::abs(error));
    }
  }
  const double left = std::sqrt(error_squared / truth_squared);
  EXPECT_LT(left, 0.25);
  EXPECT_LT(worst_off_step, 0.06);
  EXPECT_EQ(statistics.num_frames, 1500);
  EXPECT_EQ(statistics.num_linked_frames, 1500);
  // The views disagreed by the steps and the drift; afterwards less.
  EXPECT_GT(statistics.rms_before, 0.04);
  EXPECT_LT(statistics.rms_after, 0.06);
}

TEST(FrameOffsetEstimatorTest, AnIdealCameraGetsNoOffsets) {
  FrameOffsetStatistics statistics;
  const std::vector<double> offsets =
      Estimate(std::vector<double>(60, 0.), 0.05, &statistics);
  for (double offset : offsets) EXPECT_NEAR(offset, 0., 0.01);
  EXPECT_LT(statistics.max_abs_offset, 0.01);
}

TEST(FrameOffsetEstimatorTest, FramesWithoutOverlapKeepZero) {
  std::mt19937 random(1);
  FrameOffsetEstimator estimator(kVoxelSize, kReferenceRange, WallVoxels());
  // Two frames 100 m apart along the wall: nothing links them.
  estimator.AddCloud(Frame(0, 1., 0.05, &random), common::Rigid3d::Identity());
  estimator.AddCloud(Frame(2000, -1., 0.05, &random),
                     common::Rigid3d::Identity());
  FrameOffsetStatistics statistics;
  const std::vector<double> offsets = estimator.Solve(&statistics);
  EXPECT_EQ(statistics.num_linked_frames, 0);
  EXPECT_EQ(offsets, std::vector<double>(2, 0.));
}

TEST(FrameOffsetEstimatorTest, PlacesCloudsWithTheirPoses) {
  // The same frames given in the map frame, or in node frames with their
  // poses: the same offsets.
  std::mt19937 random(3);
  FrameOffsetEstimator in_map(kVoxelSize, kReferenceRange, WallVoxels());
  FrameOffsetEstimator in_nodes(kVoxelSize, kReferenceRange, WallVoxels());
  for (int i = 0; i < 50; ++i) {
    const ThermalCloud cloud = Frame(i, i < 25 ? 0. : 0.4, 0.02, &random);
    in_map.AddCloud(cloud, common::Rigid3d::Identity());
    // The node 0.05 i along x and turned by 90 degrees.
    const common::Rigid3d map_from_node(
        Eigen::Vector3d(0.05 * i, 0., 0.),
        Eigen::Quaterniond(
            Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
    ThermalCloud in_node = cloud;
    for (ThermalPoint& point : in_node.points) {
      point.position = (map_from_node.inverse() * point.position.cast<double>())
                           .cast<float>();
    }
    in_nodes.AddCloud(in_node, map_from_node);
  }
  const std::vector<double> expected = in_map.Solve();
  const std::vector<double> offsets = in_nodes.Solve();
  ASSERT_EQ(offsets.size(), expected.size());
  for (size_t i = 0; i < offsets.size(); ++i) {
    EXPECT_NEAR(offsets[i], expected[i], 1e-3) << "frame " << i;
  }
  EXPECT_GT(offsets.back() - offsets.front(), 0.2);
}

TEST(FrameOffsetEstimatorTest, OnlyWallVoxelsCount) {
  // The second frame also sees a spot off the walls (an extruded floor hit)
  // 3 degC warmer than in the first: it does not move the offsets.
  std::mt19937 random(5);
  FrameOffsetEstimator estimator(kVoxelSize, kReferenceRange, WallVoxels());
  ThermalCloud first = Frame(0, 0., 0.02, &random);
  ThermalCloud second = Frame(1, 0., 0.02, &random);
  for (int k = 0; k < 2000; ++k) {
    ThermalPoint point = first.points[0];
    point.position = Eigen::Vector3f(0.01f * (k % 100), 5.f, 0.01f * (k / 100));
    point.temperature = 20.f;
    first.points.push_back(point);
    point.temperature = 23.f;
    second.points.push_back(point);
  }
  estimator.AddCloud(first, common::Rigid3d::Identity());
  estimator.AddCloud(second, common::Rigid3d::Identity());
  const std::vector<double> offsets = estimator.Solve();
  ASSERT_EQ(offsets.size(), 2u);
  EXPECT_NEAR(offsets[1] - offsets[0], 0., 0.01);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
