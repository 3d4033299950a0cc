#include "thermal_slam/monitor/site_monitor.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "common/lua_configuration.h"
#include "common/math.h"
#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/monitor/wall_detection.h"

namespace thermal_slam {
namespace monitor {
namespace {

proto::MonitorOptions TestOptions() {
  proto::MonitorOptions options;
  auto* r = options.mutable_registration();
  r->set_coarse_resolution(0.1);
  r->set_coarse_voxel_size(0.2);
  r->set_coarse_blur_cells(2);
  r->set_coarse_branch_and_bound_depth(7);
  r->set_coarse_min_score(0.35);
  r->set_icp_voxel_size(0.05);
  for (double d : {0.5, 0.25, 0.1}) r->add_icp_max_correspondence_distances(d);
  r->set_huber_scale(0.03);
  r->set_icp_max_iterations(30);
  r->set_icp_convergence_translation(1e-4);
  r->set_icp_convergence_rotation_degrees(1e-3);
  r->set_max_normal_angle_degrees(45.);
  r->set_inlier_distance(0.1);
  r->set_min_fitness(0.5);
  r->set_max_rms(0.06);
  r->set_min_constraint(0.05);
  auto* g = options.mutable_measurement_grid();
  g->set_detection_voxel_size(0.05);
  g->set_angle_bin_degrees(3.);
  g->set_offset_bin(0.05);
  g->set_line_inlier_distance(0.06);
  g->set_max_normal_angle_degrees(20.);
  g->set_max_gap(0.5);
  g->set_min_wall_length(0.8);
  g->set_min_wall_points(12);
  g->set_spacing(0.1);
  g->set_coverage_distance(0.1);
  g->set_coverage_margin(0.2);
  g->set_min_wall_height(1.0);
  auto* s = options.mutable_sampling();
  s->set_radius(0.08);
  s->set_max_normal_angle_degrees(45.);
  s->set_min_views(1);
  s->set_max_standard_deviation(3.);
  s->set_reference_standard_deviation(0.5);
  s->set_min_points(1);
  return options;
}

// The true temperature of the test site (site frame) at a session.
double TrueTemperature(const Eigen::Vector3d& p, int session) {
  return 20. + 5. * session + 2. * std::sin(p.x()) + 0.5 * p.z();
}

// Inner faces of a polygon (counter-clockwise corners), 2.5 m high, points
// every 4 cm, in the site frame.
void AddRoom(const std::vector<Eigen::Vector2d>& corners, int session,
             std::mt19937* rng, std::vector<SurfacePoint>* points) {
  std::normal_distribution<double> noise(0., 0.005);
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d a = corners[i];
    const Eigen::Vector2d b = corners[(i + 1) % corners.size()];
    const Eigen::Vector2d t = (b - a).normalized();
    const Eigen::Vector2d n(-t.y(), t.x());
    for (double s = 0.; s <= (b - a).norm(); s += 0.04) {
      for (double z = 0.02; z < 2.5; z += 0.04) {
        SurfacePoint p;
        const Eigen::Vector2d xy = a + s * t + n * noise(*rng);
        p.position = Eigen::Vector3d(xy.x(), xy.y(), z);
        p.normal = n;
        p.temperature =
            static_cast<float>(TrueTemperature(p.position, session));
        p.standard_deviation = 0.2f;
        p.num_views = 3;
        points->push_back(p);
      }
    }
  }
}

// An L-shaped room plus a small square room beside it.
std::vector<SurfacePoint> SiteMap(int session, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<SurfacePoint> points;
  AddRoom({{0., 0.}, {10., 0.}, {10., 3.}, {5., 3.}, {5., 7.}, {0., 7.}},
          session, &rng, &points);
  AddRoom({{11., 0.}, {14., 0.}, {14., 3.}, {11., 3.}}, session, &rng, &points);
  return points;
}

SessionInput MakeInput(std::vector<SurfacePoint> map_points,
                       const std::string& sha, double hours) {
  SessionInput input;
  input.state_path = "/sessions/" + sha + ".pbstream";
  input.state_sha256 = sha;
  input.metadata.set_site_name("test_site");
  input.metadata.set_start_time_ns(static_cast<int64_t>(hours * 3600.) *
                                   1000000000);
  input.metadata.set_hours_since_pour(hours);
  input.map_points = std::move(map_points);
  return input;
}

std::string TemporaryDatabase(const std::string& name) {
  const std::filesystem::path directory =
      common::testing::ScratchDirectory("site_monitor_test");
  const std::filesystem::path path = directory / name;
  std::filesystem::remove(path);
  return path.string();
}

TEST(WallDetectionTest, FindsTheFacesAndLaysTheGrid) {
  const std::vector<WallFace> walls =
      DetectWalls(SiteMap(0, 1), TestOptions().measurement_grid());
  // Six faces of the L, four of the square room.
  ASSERT_EQ(walls.size(), 10u);
  double total_length = 0.;
  for (const WallFace& wall : walls) {
    total_length += wall.length();
    EXPECT_NEAR(wall.height, 2.4, 0.1);
    EXPECT_NEAR(wall.floor_z, 0.05, 0.05);
    // The normal points to the left of start -> end.
    const Eigen::Vector2d t = wall.direction();
    EXPECT_NEAR(wall.normal.dot(Eigen::Vector2d(-t.y(), t.x())), 1., 1e-6);
  }
  EXPECT_NEAR(total_length, 34. + 12., 0.5);
  const std::vector<GridPoint> grid = LayMeasurementGrid(walls[0], 0.1);
  EXPECT_EQ(grid.size(),
            static_cast<size_t>(std::floor(walls[0].length() / 0.1)) *
                static_cast<size_t>(std::floor(walls[0].height / 0.1)));
}

TEST(WallDetectionTest, LowFacesAreNotWalls) {
  std::vector<SurfacePoint> points = SiteMap(0, 1);
  // A handrail band 0.15 to 0.65 m high, 4 m long, in the middle of the L.
  for (double s = 0.; s <= 4.; s += 0.04) {
    for (double z = 0.15; z <= 0.65; z += 0.04) {
      SurfacePoint p;
      p.position = Eigen::Vector3d(2. + s, 1.5, z);
      p.normal = Eigen::Vector2d(0., -1.);
      p.temperature = 14.f;
      p.standard_deviation = 0.2f;
      p.num_views = 3;
      points.push_back(p);
    }
  }
  EXPECT_EQ(DetectWalls(points, TestOptions().measurement_grid()).size(), 10u);
  proto::MonitorMeasurementGridOptions low = TestOptions().measurement_grid();
  low.set_min_wall_height(0.);
  EXPECT_EQ(DetectWalls(points, low).size(), 11u);
}

TEST(SiteMonitorTest, RegistersLaterSessionsAndFollowsEachPoint) {
  const std::string path = TemporaryDatabase("site.db");
  auto db = io::SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok()) << db.status();
  const proto::MonitorOptions options = TestOptions();
  SessionInput first_input = MakeInput(SiteMap(0, 1), "s1", 24.);
  first_input.map = io::SiteSessionMapRow{0, 0.05, -1., -2., "png bytes"};
  const auto first = AddSessionToSite(first_input, options, db->get());
  ASSERT_TRUE(first.ok()) << first.status();
  EXPECT_TRUE(first->defines_site);
  EXPECT_EQ(first->new_walls, 10);
  EXPECT_GT(first->new_points, 4000);
  EXPECT_GT(first->samples, 0.95 * first->new_points);

  // The second robot started 3 m away, turned by 130 degrees.
  const common::Rigid2d site_from_session(Eigen::Vector2d(3., -1.),
                                          common::DegToRad(130.));
  const auto second = AddSessionToSite(
      MakeInput(
          TransformSurfacePoints(SiteMap(1, 2), site_from_session.inverse()),
          "s2", 48.),
      options, db->get());
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_FALSE(second->defines_site);
  EXPECT_LT((second->registration.site_from_session.translation() -
             site_from_session.translation())
                .norm(),
            0.01);
  EXPECT_EQ(second->new_walls, 0);
  EXPECT_EQ(second->site_points, first->new_points);

  const auto series = LoadSiteSeries(**db);
  ASSERT_TRUE(series.ok()) << series.status();
  EXPECT_EQ(series->site_name, "test_site");
  ASSERT_EQ(series->sessions.size(), 2u);
  // The state files' hours since the pour reach the curing analytics.
  EXPECT_EQ(series->sessions[0].hours_since_pour, 24.);
  EXPECT_EQ(series->sessions[1].hours_since_pour, 48.);
  // Session 1's map is kept for the site plan; session 2 had none. The
  // registration places session 2's frame.
  ASSERT_EQ(series->maps.size(), 1u);
  EXPECT_EQ(series->maps[0].session_id, first->session_id);
  EXPECT_EQ(series->maps[0].origin, Eigen::Vector2d(-1., -2.));
  EXPECT_EQ(series->maps[0].png, "png bytes");
  EXPECT_LT((series->sessions[1].site_from_session_translation -
             site_from_session.translation())
                .norm(),
            0.01);
  ASSERT_EQ(series->walls.size(), 10u);
  double error_sum = 0.;
  int count = 0;
  for (const curing::MeasurementPoint& point : series->points) {
    for (size_t k = 0; k < point.samples.size(); ++k) {
      const int session =
          point.samples[k].session_id == first->session_id ? 0 : 1;
      error_sum += std::abs(point.samples[k].temperature -
                            TrueTemperature(point.position, session));
      ++count;
    }
  }
  EXPECT_GT(count, static_cast<int>(1.9 * series->points.size()));
  EXPECT_LT(error_sum / count, 0.1);
}

// Session 2 seen by a camera off by +3 degC with a gain of 1.02, and two
// precise probes in the site's frame on walls of different temperature.
class SiteProbesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TemporaryDatabase("probes.db");
    db_ = *io::SiteDatabase::Open(path_, true);
    ASSERT_TRUE(AddSessionToSite(MakeInput(SiteMap(0, 1), "p1", 24.),
                                 TestOptions(), db_.get())
                    .ok());
    std::vector<SurfacePoint> points =
        TransformSurfacePoints(SiteMap(1, 2), site_from_session_.inverse());
    const common::Time start = common::FromNanoseconds(kStartNs);
    for (SurfacePoint& p : points) {
      p.temperature = 1.02f * p.temperature + 3.f;
      p.first_time = p.last_time = start + common::FromSeconds(100.);
    }
    input_ = MakeInput(std::move(points), "p2", 48.);
    input_.session_start = start;
    input_.session_end = start + common::FromSeconds(300.);
    thermal::ReferenceReadings probes;
    probes.path = "probes.csv";
    for (const Eigen::Vector3d& at :
         {Eigen::Vector3d(2., 0., 1.2), Eigen::Vector3d(10., 1.5, 0.6)}) {
      thermal::ReferenceReading reading;
      reading.line = static_cast<int>(probes.readings.size()) + 2;
      reading.time_s = kStartNs * 1e-9 + 150.;
      reading.position = at;
      reading.temperature = TrueTemperature(at, 1);
      probes.readings.push_back(reading);
    }
    input_.probes = probes;
    // Thermocouple-grade probes (the readings are the truth): they determine
    // the gain, which a logger's +-0.5 degC would leave at its prior.
    input_.probe_fit.reading_stddev = 0.01;
  }

  static constexpr int64_t kStartNs = 48ll * 3600 * 1000000000;
  const common::Rigid2d site_from_session_{Eigen::Vector2d(3., -1.),
                                           common::DegToRad(130.)};
  std::string path_;
  std::unique_ptr<io::SiteDatabase> db_;
  SessionInput input_;
};

TEST_F(SiteProbesTest, AnchorsTheSessionToProbesInTheSiteFrame) {
  const auto report = AddSessionToSite(input_, TestOptions(), db_.get());
  ASSERT_TRUE(report.ok()) << report.status();
  ASSERT_TRUE(report->temperature_correction.has_value());
  const thermal::TemperatureCorrection& c = *report->temperature_correction;
  EXPECT_TRUE(c.fitted_gain);
  EXPECT_NEAR(c.gain, 1.02, 0.01);
  EXPECT_NEAR(c.offset, 3., 0.2);
  ASSERT_EQ(c.probes.size(), 2u);
  // The residuals are reported where the probes are: the site's frame.
  EXPECT_EQ(c.probes[1].position, Eigen::Vector3d(10., 1.5, 0.6));
  for (const thermal::ProbeResidual& probe : c.probes) {
    EXPECT_LT(std::abs(probe.residual()), 0.05) << probe.line;
  }
  const auto series = LoadSiteSeries(*db_);
  ASSERT_TRUE(series.ok()) << series.status();
  double error_sum = 0.;
  int count = 0;
  for (const curing::MeasurementPoint& point : series->points) {
    for (const auto& sample : point.samples) {
      if (sample.session_id != report->session_id) continue;
      error_sum +=
          std::abs(sample.temperature - TrueTemperature(point.position, 1));
      ++count;
    }
  }
  ASSERT_GT(count, 1000);
  EXPECT_LT(error_sum / count, 0.1);
}

TEST_F(SiteProbesTest, AProbeAwayFromTheWallsChangesNothing) {
  // Inside the L-shaped room, 2 m from every wall.
  input_.probes->readings[1].position = Eigen::Vector3d(2.5, 2., 1.);
  const auto report = AddSessionToSite(input_, TestOptions(), db_.get());
  ASSERT_FALSE(report.ok());
  EXPECT_THAT(std::string(report.status().message()),
              ::testing::AllOf(::testing::HasSubstr("probes.csv:3"),
                               ::testing::HasSubstr("nothing was changed")));
  const auto series = LoadSiteSeries(*db_);
  ASSERT_TRUE(series.ok()) << series.status();
  EXPECT_EQ(series->sessions.size(), 1u);
}

TEST(SiteMonitorTest, ExtendsTheSiteWithNewWalls) {
  const std::string path = TemporaryDatabase("extend.db");
  auto db = io::SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok());
  std::mt19937 rng(5);
  std::vector<SurfacePoint> l_room;
  AddRoom({{0., 0.}, {10., 0.}, {10., 3.}, {5., 3.}, {5., 7.}, {0., 7.}}, 0,
          &rng, &l_room);
  ASSERT_TRUE(
      AddSessionToSite(MakeInput(l_room, "a", 24.), TestOptions(), db->get())
          .ok());
  const auto report = AddSessionToSite(MakeInput(SiteMap(1, 6), "b", 48.),
                                       TestOptions(), db->get());
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->new_walls, 4);  // the square room
  EXPECT_EQ((*db)->Walls()->size(), 10u);
}

TEST(SiteMonitorTest, RefusesADifferentSiteAndTheSameSessionTwice) {
  const std::string path = TemporaryDatabase("refuse.db");
  auto db = io::SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE(AddSessionToSite(MakeInput(SiteMap(0, 1), "s1", 24.),
                               TestOptions(), db->get())
                  .ok());
  const int64_t samples_before = *(*db)->CountSamples();
  std::mt19937 rng(9);
  std::vector<SurfacePoint> corridor;
  AddRoom({{0., 0.}, {25., 0.}, {25., 2.4}, {0., 2.4}}, 1, &rng, &corridor);
  const auto refused = AddSessionToSite(MakeInput(corridor, "other", 48.),
                                        TestOptions(), db->get());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.status().message().find("does not register"),
            std::string::npos)
      << refused.status();
  EXPECT_EQ((*db)->Sessions()->size(), 1u);
  EXPECT_EQ(*(*db)->CountSamples(), samples_before);

  const auto same_time = AddSessionToSite(MakeInput(SiteMap(0, 3), "s3", 24.),
                                          TestOptions(), db->get());
  ASSERT_FALSE(same_time.ok());
  EXPECT_NE(same_time.status().message().find("one session per time"),
            std::string::npos)
      << same_time.status();

  const auto twice = AddSessionToSite(MakeInput(SiteMap(0, 1), "s1", 24.),
                                      TestOptions(), db->get());
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.status().code(), absl::StatusCode::kAlreadyExists);
  EXPECT_EQ((*db)->Sessions()->size(), 1u);
}

TEST(SurfacePointsTest, NamesTheBadColumn) {
  proto::ThermalMapState map;
  for (float v : {1.f, 2.f, 3.f}) map.add_xyz(v);
  map.add_normal_xy(1.f);
  map.add_normal_xy(0.f);
  map.add_temperature(20.f);
  map.add_standard_deviation(0.1f);
  // num_views missing.
  auto points = SurfacePointsFromThermalMap(map, "s.pbstream");
  ASSERT_FALSE(points.ok());
  EXPECT_NE(points.status().message().find("thermal_map.num_views"),
            std::string::npos)
      << points.status();
  map.add_num_views(2);
  map.set_normal_xy(0, 0.f);
  points = SurfacePointsFromThermalMap(map, "s.pbstream");
  ASSERT_FALSE(points.ok());
  EXPECT_NE(points.status().message().find("unit vector"), std::string::npos);
  map.set_normal_xy(0, 1.f);
  points = SurfacePointsFromThermalMap(map, "s.pbstream");
  ASSERT_TRUE(points.ok());
  EXPECT_EQ(points->size(), 1u);
}

TEST(MonitorOptionsTest, TheShippedDefaultsLoadAndValidate) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::MonitorOptions options;
  const absl::Status status =
      common::LoadLuaConfiguration(resolver, "monitor.lua", &options);
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_TRUE(ValidateMonitorOptions(options).ok());
  EXPECT_DOUBLE_EQ(options.measurement_grid().spacing(), 0.10);
  options.mutable_sampling()->set_radius(0.);
  const absl::Status invalid = ValidateMonitorOptions(options);
  EXPECT_NE(invalid.message().find("sampling.radius"), std::string::npos)
      << invalid;
}

}  // namespace
}  // namespace monitor
}  // namespace thermal_slam
