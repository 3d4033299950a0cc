#include "thermal_slam/thermal/thermal_odometry.h"

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "opencv2/core/mat.hpp"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_projection_for_testing.h"
#include "thermal_slam/thermal/wall_texture_map_for_testing.h"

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

// Rendered frames, through the plugin's projection (thermal_cloud.h): a
// camera at the laser looks along x at a wall at x = kWallDistance (optical
// z = x, x = -y, y = -z), 160 x 120 at f = 100 px, so a pixel spans 1.5 cm of
// the wall. The robot moves along the wall, along y.
constexpr double kWallDistance = 1.5;

// The frame of a camera at y = 'camera_y': each pixel reads the texture
// (along the wall, height) where its ray meets the wall, plus 50 mK of noise.
cv::Mat RenderWall(double camera_y, const Texture& texture,
                   std::mt19937* noise) {
  std::normal_distribution<float> netd(0.f, 0.05f);
  cv::Mat image(120, 160, CV_32FC1);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const double y = camera_y - kWallDistance * (u - 80.) / 100.;
      const double z = -kWallDistance * (v - 60.) / 100.;
      image.at<float>(v, u) = texture(y, z) + netd(*noise);
    }
  }
  return image;
}

// The wall points of the frame a camera at y = 'camera_y' sees, with the
// laser's returns of the wall every centimetre, placed at y = 'placed_y'.
std::vector<TexturePoint> RenderedFrame(double camera_y, double placed_y,
                                        const Texture& texture,
                                        std::mt19937* noise,
                                        std::vector<Eigen::Vector2f>* normals) {
  sensor::PointCloud returns;
  for (double y = -3.; y <= 3.; y += 0.01) {
    returns.emplace_back(kWallDistance, y - camera_y, 0.f);
  }
  const ThermalCloud cloud = ComputeThermalCloud(
      ComputeWallColumns(returns, testing::ExtrusionOptions(),
                         testing::ProjectionOptions()),
      ExtrusionHeights(0.4, 3.0, testing::ExtrusionOptions()),
      testing::CameraFromNode(), testing::Camera(),
      RenderWall(camera_y, texture, noise), testing::ProjectionOptions());
  std::vector<TexturePoint> points;
  normals->clear();
  for (const ThermalPoint& point : cloud.points) {
    points.push_back({point.position + Eigen::Vector3f(0.f, placed_y, 0.f),
                      point.temperature});
    normals->push_back(point.normal);
  }
  return points;
}

TEST(ThermalOdometryTest, FindsASubPixelShiftBetweenTwoRenderedFrames) {
  std::mt19937 noise(3);
  std::vector<Eigen::Vector2f> normals;
  WallTextureMap map(0.02, 1000000);
  map.Insert(RenderedFrame(0., 0., Patchy, &noise, &normals), 1.);
  // The second frame 0.25 m on, placed with a prediction that is 'truth'
  // (under a pixel's 1.5 cm) short of it: found to a tenth of a pixel.
  for (const double truth : {0.0137, -0.0062, 0.0041}) {
    const std::vector<TexturePoint> frame =
        RenderedFrame(0.25, 0.25 - truth, Patchy, &noise, &normals);
    ASSERT_GT(frame.size(), 1000u);
    const std::optional<AlongRegistration> found =
        RegisterAlong(frame, normals, map, Eigen::Vector2d::UnitY(), Options());
    ASSERT_TRUE(found.has_value()) << truth;
    EXPECT_NEAR(found->shift, truth, 0.0015) << truth;
    EXPECT_LT(found->shift_stddev, 0.005) << truth;
  }
  // The same frames of a flat wall: no shift.
  const Texture flat = [](float, float) { return 20.f; };
  WallTextureMap flat_map(0.02, 1000000);
  flat_map.Insert(RenderedFrame(0., 0., flat, &noise, &normals), 1.);
  const std::vector<TexturePoint> frame =
      RenderedFrame(0.25, 0.25 - 0.0137, flat, &noise, &normals);
  EXPECT_FALSE(RegisterAlong(frame, normals, flat_map, Eigen::Vector2d::UnitY(),
                             Options())
                   .has_value());
}

TEST(ThermalOdometryTest, PhotometricJacobianIsTheNumericalDerivative) {
  WallTextureMap map(0.02, 1000000);
  map.Insert(Wall(0.f, 4.f, 0.f, Patchy), 1.);
  // Along the wall, and slanted across it (the map's gradient across the
  // one-voxel wall takes part).
  for (const Eigen::Vector2f& along :
       {Eigen::Vector2f(1.f, 0.f), Eigen::Vector2f(0.96f, 0.28f)}) {
    const double h = 1e-4;
    int num_checked = 0;
    for (const TexturePoint& point : Wall(1.f, 3.f, 0.f, Patchy)) {
      for (const double shift : {-0.037, 0.0113, 0.08}) {
        // Away from the voxel-centre lines, where the derivative jumps.
        const Eigen::Vector2f at =
            point.position.head<2>() + static_cast<float>(shift) * along;
        if (!testing::InsideAnInterpolationCell(at, 0.02, 0.0004)) continue;
        const std::optional<PhotometricResidual> residual =
            EvaluatePhotometricResidual(point, map, along, shift);
        const std::optional<PhotometricResidual> ahead =
            EvaluatePhotometricResidual(point, map, along, shift + h);
        const std::optional<PhotometricResidual> behind =
            EvaluatePhotometricResidual(point, map, along, shift - h);
        if (!residual.has_value() || !ahead.has_value() ||
            !behind.has_value()) {
          continue;
        }
        const double numerical =
            (ahead->difference - behind->difference) / (2. * h);
        ASSERT_NEAR(residual->derivative, numerical, 0.05)
            << point.position.transpose() << " shift " << shift;
        ++num_checked;
      }
    }
    EXPECT_GT(num_checked, 10000) << along.transpose();
  }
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

TEST(ThermalOdometryTest, TheWindowWidensAfterAMinimumBeyondItsEdge) {
  // A cost that falls towards the window's edge and beyond: the minimum at
  // 0.3 m, twice the half-width, is found by widening the window; at 0.8 m,
  // beyond four half-widths, the cost still falls at the widened edge and
  // nothing is taken for the answer.
  const Texture bowl = [](float x, float) {
    return 20.f + (x - 2.f) * (x - 2.f);
  };
  WallTextureMap map(0.02, 1000000);
  map.Insert(Wall(0.f, 4.f, 0.f, bowl), 1.);
  for (const float truth : {0.1f, 0.3f, -0.3f}) {
    const std::vector<TexturePoint> frame = Wall(1.f, 3.f, truth, bowl);
    const std::optional<AlongRegistration> found = RegisterAlong(
        frame, Normals(frame.size()), map, Eigen::Vector2d::UnitX(), Options());
    ASSERT_TRUE(found.has_value()) << truth;
    EXPECT_NEAR(found->shift, truth, 0.003) << truth;
  }
  const std::vector<TexturePoint> far = Wall(1.f, 3.f, 0.8f, bowl);
  EXPECT_FALSE(RegisterAlong(far, Normals(far.size()), map,
                             Eigen::Vector2d::UnitX(), Options())
                   .has_value());
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
