#include "thermal_slam/registration/session_registration.h"

#include <cmath>
#include <random>

#include "common/math.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace registration {
namespace {

proto::MonitorRegistrationOptions TestOptions() {
  proto::MonitorRegistrationOptions options;
  options.set_coarse_resolution(0.1);
  options.set_coarse_voxel_size(0.2);
  options.set_coarse_blur_cells(2);
  options.set_coarse_branch_and_bound_depth(7);
  options.set_coarse_min_score(0.35);
  options.set_icp_voxel_size(0.05);
  for (double d : {0.5, 0.25, 0.1}) {
    options.add_icp_max_correspondence_distances(d);
  }
  options.set_huber_scale(0.03);
  options.set_icp_max_iterations(30);
  options.set_icp_convergence_translation(1e-4);
  options.set_icp_convergence_rotation_degrees(1e-3);
  options.set_max_normal_angle_degrees(45.);
  options.set_inlier_distance(0.1);
  options.set_min_fitness(0.5);
  options.set_max_rms(0.06);
  options.set_min_constraint(0.05);
  return options;
}

// Points every 2 cm on the segment a -> b, normal to its left, with Gaussian
// noise across the wall.
void AddWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             std::mt19937* rng, double noise, WallCloud* cloud) {
  std::normal_distribution<double> gaussian(0., noise);
  const Eigen::Vector2d direction = (b - a).normalized();
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  const int n = static_cast<int>((b - a).norm() / 0.02);
  for (int i = 0; i <= n; ++i) {
    cloud->points.push_back(a + (b - a) * i / n + normal * gaussian(*rng));
    cloud->normals.push_back(normal);
  }
}

// The inside of a closed polygon given counter-clockwise (normals inwards).
WallCloud Room(const std::vector<Eigen::Vector2d>& corners, double noise,
               unsigned seed) {
  std::mt19937 rng(seed);
  WallCloud cloud;
  for (size_t i = 0; i < corners.size(); ++i) {
    AddWall(corners[i], corners[(i + 1) % corners.size()], &rng, noise, &cloud);
  }
  return cloud;
}

// An L-shaped room, 12 m x 8 m with a 6 m x 4 m notch, and a square column.
WallCloud LRoom(double noise, unsigned seed) {
  WallCloud room =
      Room({{0., 0.}, {12., 0.}, {12., 4.}, {6., 4.}, {6., 8.}, {0., 8.}},
           noise, seed);
  // The column's faces point outwards (clockwise corners).
  const WallCloud column =
      Room({{3., 2.}, {3., 2.6}, {3.6, 2.6}, {3.6, 2.}}, noise, seed + 1);
  room.points.insert(room.points.end(), column.points.begin(),
                     column.points.end());
  room.normals.insert(room.normals.end(), column.normals.begin(),
                      column.normals.end());
  return room;
}

class RegistrationTest : public ::testing::TestWithParam<double> {};

TEST_P(RegistrationTest, RecoversAKnownTransformFromAnyStartYaw) {
  const WallCloud site = LRoom(0.01, 1);
  // The session sees the same room from a robot that started elsewhere: its
  // map frame is site_from_session^-1 of the site's.
  const common::Rigid2d site_from_session(Eigen::Vector2d(4.3, -2.7),
                                          common::DegToRad(GetParam()));
  WallCloud session =
      TransformWallCloud(LRoom(0.01, 7), site_from_session.inverse());
  // ... and misses part of it.
  session.points.resize(session.points.size() * 8 / 10);
  session.normals.resize(session.points.size());

  const RegistrationResult result =
      RegisterSession(session, site, TestOptions());
  ASSERT_TRUE(result.accepted) << result.reason;
  EXPECT_LT(
      (result.site_from_session.translation() - site_from_session.translation())
          .norm(),
      0.01);
  EXPECT_LT(std::abs(common::NormalizeAngleDifference(
                result.site_from_session.rotation().angle() -
                site_from_session.rotation().angle())),
            common::DegToRad(0.2));
  EXPECT_GT(result.fitness, 0.95);
  EXPECT_LT(result.rms, 0.02);
  EXPECT_GT(result.coarse_score, 0.5);
  EXPECT_GT(result.constraint, 0.2);
}

INSTANTIATE_TEST_SUITE_P(StartYaws, RegistrationTest,
                         ::testing::Values(0., 37., 121., -160., 179.));

TEST(RegistrationRefusalTest, RefusesADifferentRoom) {
  const WallCloud site = LRoom(0.01, 1);
  // A long narrow room with a niche: nothing like the L.
  const WallCloud other = Room({{0., 0.},
                                {20., 0.},
                                {20., 2.4},
                                {9., 2.4},
                                {9., 3.4},
                                {8., 3.4},
                                {8., 2.4},
                                {0., 2.4}},
                               0.01, 3);
  const RegistrationResult result = RegisterSession(other, site, TestOptions());
  EXPECT_FALSE(result.accepted);
  EXPECT_FALSE(result.reason.empty());
  EXPECT_LT(result.fitness, 0.5);
}

TEST(RegistrationRefusalTest, RefusesAStraightWallAsAmbiguous) {
  std::mt19937 rng(4);
  WallCloud site;
  AddWall({0., 0.}, {30., 0.}, &rng, 0.01, &site);
  WallCloud session;
  AddWall({5., 0.}, {15., 0.}, &rng, 0.01, &session);
  const RegistrationResult result =
      RegisterSession(session, site, TestOptions());
  EXPECT_FALSE(result.accepted);
  EXPECT_NE(result.reason.find("slide along"), std::string::npos)
      << result.reason;
  EXPECT_LT(result.constraint, 0.01);
}

TEST(RegistrationRefusalTest, RefusesAnEmptySession) {
  const RegistrationResult result =
      RegisterSession(WallCloud(), LRoom(0.01, 1), TestOptions());
  EXPECT_FALSE(result.accepted);
  EXPECT_EQ(result.reason, "the session has no wall points");
}

TEST(RegistrationOptionsTest, NamesTheBadKey) {
  proto::MonitorRegistrationOptions options = TestOptions();
  options.set_inlier_distance(-1.);
  absl::Status status = ValidateRegistrationOptions(options);
  EXPECT_NE(status.message().find("registration.inlier_distance"),
            std::string::npos)
      << status;
  options = TestOptions();
  options.set_icp_max_correspondence_distances(2, 0.7);
  status = ValidateRegistrationOptions(options);
  EXPECT_NE(status.message().find("icp_max_correspondence_distances[3]"),
            std::string::npos)
      << status;
  EXPECT_TRUE(ValidateRegistrationOptions(TestOptions()).ok());
}

}  // namespace
}  // namespace registration
}  // namespace thermal_slam
