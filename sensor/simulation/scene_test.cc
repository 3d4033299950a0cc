#include "sensor/simulation/scene.h"

#include <random>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

proto::SimWallOptions Wall(double x0, double y0, double x1, double y1) {
  proto::SimWallOptions wall;
  wall.mutable_from()->set_x(x0);
  wall.mutable_from()->set_y(y0);
  wall.mutable_to()->set_x(x1);
  wall.mutable_to()->set_y(y1);
  wall.set_thickness(0.2);
  wall.set_height(3.);
  return wall;
}

proto::SimSiteOptions FlatSite() {
  proto::SimSiteOptions site;
  site.mutable_ceiling()->set_present(true);
  site.mutable_ceiling()->set_height(3.);
  site.set_grid_cell_size(1.);
  // A wall along x = 5 from y = -5 to 5 with a door at y -1..0 and a window
  // (sill 1.0, head 2.0) at y 1..2.
  proto::SimWallOptions wall = Wall(5., -5., 5., 5.);
  auto* door = wall.add_openings();
  door->set_kind(proto::SimOpeningOptions::DOOR);
  door->set_offset(4.);
  door->set_width(1.);
  door->set_sill_height(0.);
  door->set_head_height(2.);
  auto* window = wall.add_openings();
  window->set_kind(proto::SimOpeningOptions::WINDOW);
  window->set_offset(6.);
  window->set_width(1.);
  window->set_sill_height(1.);
  window->set_head_height(2.);
  *site.add_walls() = wall;
  *site.add_walls() = Wall(10., -5., 10., 5.);
  auto* column = site.add_columns();
  column->mutable_center()->set_x(2.);
  column->mutable_center()->set_y(3.);
  column->set_size_x(0.4);
  column->set_size_y(0.4);
  column->set_yaw_degrees(45.);
  column->set_height(3.);
  return site;
}

TEST(SceneTest, HitsTheWallFaceAtItsDistance) {
  const Scene scene(FlatSite());
  const auto hit = scene.CastRay(Eigen::Vector3d(0., -3., 0.4),
                                 Eigen::Vector3d::UnitX(), 30., false);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 4.9, 1e-9);  // face at x = 5 - 0.1
  EXPECT_EQ(hit->material, Material::kConcrete);
  EXPECT_NEAR(hit->normal.x(), -1., 1e-12);
}

TEST(SceneTest, PassesThroughADoorToTheNextWall) {
  const Scene scene(FlatSite());
  const auto hit = scene.CastRay(Eigen::Vector3d(0., -0.5, 0.4),
                                 Eigen::Vector3d::UnitX(), 30., false);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 9.9, 1e-9);
  // Above the door head the lintel is hit.
  const auto lintel = scene.CastRay(Eigen::Vector3d(0., -0.5, 2.5),
                                    Eigen::Vector3d::UnitX(), 30., false);
  ASSERT_TRUE(lintel.has_value());
  EXPECT_NEAR(lintel->distance, 4.9, 1e-9);
}

TEST(SceneTest, WindowGlassStopsTheCameraButNotAPassingLaser) {
  const Scene scene(FlatSite());
  const Eigen::Vector3d origin(0., 1.5, 1.5);
  const auto camera =
      scene.CastRay(origin, Eigen::Vector3d::UnitX(), 30., false);
  ASSERT_TRUE(camera.has_value());
  EXPECT_EQ(camera->material, Material::kGlass);
  EXPECT_NEAR(camera->distance, 4.995, 1e-9);
  const auto laser = scene.CastRay(origin, Eigen::Vector3d::UnitX(), 30., true);
  ASSERT_TRUE(laser.has_value());
  EXPECT_NEAR(laser->distance, 9.9, 1e-9);
  // Below the sill the parapet is concrete.
  const auto sill = scene.CastRay(Eigen::Vector3d(0., 1.5, 0.4),
                                  Eigen::Vector3d::UnitX(), 30., true);
  ASSERT_TRUE(sill.has_value());
  EXPECT_NEAR(sill->distance, 4.9, 1e-9);
}

TEST(SceneTest, HitsFloorAndCeiling) {
  const Scene scene(FlatSite());
  const Eigen::Vector3d down = Eigen::Vector3d(1., 0., -0.2).normalized();
  const auto floor =
      scene.CastRay(Eigen::Vector3d(0., -3., 0.4), down, 30., false);
  ASSERT_TRUE(floor.has_value());
  EXPECT_EQ(floor->material, Material::kFloor);
  EXPECT_NEAR(floor->point.z(), 0., 1e-6);
  EXPECT_NEAR(floor->point.x(), 2., 1e-6);
  const Eigen::Vector3d up = Eigen::Vector3d(1., 0., 2.).normalized();
  const auto ceiling =
      scene.CastRay(Eigen::Vector3d(0., -3., 0.4), up, 30., false);
  ASSERT_TRUE(ceiling.has_value());
  EXPECT_EQ(ceiling->material, Material::kCeiling);
  EXPECT_NEAR(ceiling->point.z(), 3., 1e-9);
}

TEST(SceneTest, UndulatingFloorIsHitOnItsSurface) {
  proto::SimSiteOptions site = FlatSite();
  auto* undulation = site.mutable_floor()->add_undulations();
  undulation->set_amplitude(0.1);
  undulation->set_wavelength(10.);
  undulation->set_direction_degrees(30.);
  const Scene scene(site);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = angle(random);
    const Eigen::Vector3d direction =
        Eigen::Vector3d(std::cos(a), std::sin(a), -0.05).normalized();
    const Eigen::Vector3d origin(0., -3.,
                                 0.4 + scene.floor().Height({0., -3.}));
    const auto hit = scene.CastRay(origin, direction, 30., false);
    if (!hit.has_value() || hit->material != Material::kFloor) continue;
    ++hits;
    EXPECT_NEAR(hit->point.z(), scene.floor().Height(hit->point.head<2>()),
                1e-6);
  }
  EXPECT_GT(hits, 50);
}

// Whatever the grid traversal returns must lie on a surface, and the way to it
// must be free: an independent check by point-to-box distances.
TEST(SceneTest, GridTraversalFindsTheNearestSurface) {
  const Scene scene(FlatSite());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1., 1.);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d origin(3. * unit(random), 4. * unit(random),
                                 1.5 + 1.2 * unit(random));
    if (scene.DistanceToNearestSurface(origin) < 0.05 ||
        scene.IsInsideSolid(origin, 0.)) {
      continue;
    }
    const Eigen::Vector3d direction =
        Eigen::Vector3d(unit(random), unit(random), 0.5 * unit(random))
            .normalized();
    const auto hit = scene.CastRay(origin, direction, 1e6, false);
    ASSERT_TRUE(hit.has_value());  // under a ceiling every ray ends somewhere
    EXPECT_LT(scene.DistanceToNearestSurface(hit->point), 1e-6);
    for (double f = 0.05; f < 0.96; f += 0.1) {
      const Eigen::Vector3d p = origin + f * hit->distance * direction;
      EXPECT_FALSE(scene.IsInsideSolid(p, 0.)) << "ray " << i;
    }
  }
}

}  // namespace
}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
