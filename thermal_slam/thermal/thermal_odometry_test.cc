#include "thermal_slam/thermal/thermal_odometry.h"

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

proto::ThermalOdometryOptions Options() {
  proto::ThermalOdometryOptions options;
  options.set_enabled(true);
  options.set_voxel_size(0.02);
  options.set_max_voxels(1000000);
  options.set_max_range(3.);
  options.set_search_half_width(0.15);
  options.set_search_step(0.01);
  options.set_max_points(3000);
  options.set_min_points(200);
  options.set_max_shift_stddev(0.005);
  return options;
}

using Texture = std::function<float(float x, float z)>;

// Points of a wall along x at y = 1 (normal -y) from x0 to x1, every 5 mm
// along it and 2 cm up it, coloured by 'texture' at x + 'shift' (the pose
// they are placed with is 'shift' behind the true one).
std::vector<TexturePoint> Wall(float x0, float x1, float shift,
                               const Texture& texture) {
  std::vector<TexturePoint> points;
  for (float x = x0; x < x1; x += 0.005f) {
    for (float z = -0.3f; z < 1.5f; z += 0.02f) {
      points.push_back({Eigen::Vector3f(x, 1.f, z), texture(x + shift, z)});
    }
  }
  return points;
}

std::vector<Eigen::Vector2f> Normals(size_t n) {
  return std::vector<Eigen::Vector2f>(n, Eigen::Vector2f(0.f, -1.f));
}

// Patches 0.1-0.3 m wide and half a degree deep, as curing concrete shows.
float Patchy(float x, float z) {
  return 20.f +
         0.5f * std::sin(2.f * M_PI * x / 0.37f) *
             std::cos(2.f * M_PI * z / 0.53f) +
         0.3f * std::sin(2.f * M_PI * x / 0.11f + 1.f);
}

TEST(ThermalOdometryTest, FindsHowFarAlongTheWallTheFrameIs) {
  WallTextureMap map(0.02, 1000000);
  map.Insert(Wall(0.f, 4.f, 0.f, Patchy), 1.);
  for (const float truth : {0.043f, -0.071f, 0.f}) {
    // A camera offset of 1.5 degC between the frames changes nothing.
    const std::vector<TexturePoint> frame = Wall(
        1.f, 3.f, truth, [](float x, float z) { return Patchy(x, z) + 1.5f; });
    const std::optional<AlongRegistration> found = RegisterAlong(
        frame, Normals(frame.size()), map, Eigen::Vector2d::UnitX(), Options());
    ASSERT_TRUE(found.has_value()) << truth;
    EXPECT_NEAR(found->shift, truth, 0.003) << truth;
    EXPECT_LT(found->shift_stddev, 0.005) << truth;
    EXPECT_GT(found->num_points, 1000);
  }
}

TEST(ThermalOdometryTest, AFlatWallFixesNothing) {
  WallTextureMap map(0.02, 1000000);
  const Texture flat = [](float, float) { return 20.f; };
  map.Insert(Wall(0.f, 4.f, 0.f, flat), 1.);
  const std::vector<TexturePoint> frame = Wall(1.f, 3.f, 0.05f, flat);
  EXPECT_FALSE(RegisterAlong(frame, Normals(frame.size()), map,
                             Eigen::Vector2d::UnitX(), Options())
                   .has_value());
}

// Camera noise of 50 mK (a Lepton's NETD), the same in every run.
Texture WithNoise(const Texture& texture) {
  auto noise = std::make_shared<std::mt19937>(7);
  return [texture, noise](float x, float z) {
    return texture(x, z) + std::normal_distribution<float>(0.f, 0.05f)(*noise);
  };
}

TEST(ThermalOdometryTest, CameraNoiseOnAFlatWallFixesNothing) {
  const Texture flat = [](float, float) { return 20.f; };
  WallTextureMap flat_map(0.02, 1000000);
  flat_map.Insert(Wall(0.f, 4.f, 0.f, WithNoise(flat)), 1.);
  WallTextureMap patchy_map(0.02, 1000000);
  patchy_map.Insert(Wall(0.f, 4.f, 0.f, WithNoise(Patchy)), 1.);
  int flat_fixes = 0;
  for (const float truth : {0.043f, -0.071f, 0.f, 0.02f, -0.11f}) {
    const std::vector<TexturePoint> flat_frame =
        Wall(1.f, 3.f, truth, WithNoise(flat));
    flat_fixes += RegisterAlong(flat_frame, Normals(flat_frame.size()),
                                flat_map, Eigen::Vector2d::UnitX(), Options())
                      .has_value();
    // The same noise on a textured wall still gives the shift.
    const std::vector<TexturePoint> frame =
        Wall(1.f, 3.f, truth, WithNoise(Patchy));
    const std::optional<AlongRegistration> found =
        RegisterAlong(frame, Normals(frame.size()), patchy_map,
                      Eigen::Vector2d::UnitX(), Options());
    ASSERT_TRUE(found.has_value()) << truth;
    EXPECT_NEAR(found->shift, truth, 0.005) << truth;
  }
  EXPECT_EQ(flat_fixes, 0);
}

TEST(ThermalOdometryTest, NeedsOverlapAndAWallAlongTheDirection) {
  WallTextureMap map(0.02, 1000000);
  map.Insert(Wall(0.f, 1.f, 0.f, Patchy), 1.);
  // Beyond what the map holds.
  const std::vector<TexturePoint> ahead = Wall(2.f, 3.f, 0.f, Patchy);
  EXPECT_FALSE(RegisterAlong(ahead, Normals(ahead.size()), map,
                             Eigen::Vector2d::UnitX(), Options())
                   .has_value());
  // A wall facing the direction (its normal along it) is not used.
  const std::vector<TexturePoint> frame = Wall(0.2f, 0.8f, 0.f, Patchy);
  const std::vector<Eigen::Vector2f> facing(frame.size(),
                                            Eigen::Vector2f(1.f, 0.f));
  EXPECT_FALSE(
      RegisterAlong(frame, facing, map, Eigen::Vector2d::UnitX(), Options())
          .has_value());
}

TEST(ThermalOdometryTest, AShiftBeyondTheWindowIsNotTakenForItsEdge) {
  // The cost falls towards the window's edge and beyond (its minimum at
  // 0.3 m): no shift at the edge is taken for the answer.
  const Texture bowl = [](float x, float) {
    return 20.f + (x - 2.f) * (x - 2.f);
  };
  WallTextureMap map(0.02, 1000000);
  map.Insert(Wall(0.f, 4.f, 0.f, bowl), 1.);
  const std::vector<TexturePoint> frame = Wall(1.f, 3.f, 0.3f, bowl);
  EXPECT_FALSE(RegisterAlong(frame, Normals(frame.size()), map,
                             Eigen::Vector2d::UnitX(), Options())
                   .has_value());
  const std::vector<TexturePoint> inside = Wall(1.f, 3.f, 0.1f, bowl);
  const std::optional<AlongRegistration> found = RegisterAlong(
      inside, Normals(inside.size()), map, Eigen::Vector2d::UnitX(), Options());
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(found->shift, 0.1, 0.003);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
