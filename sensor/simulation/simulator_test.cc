#include "sensor/simulation/simulator.h"

#include <chrono>
#include <cmath>
#include <unordered_map>

#include "common/math.h"
#include "glog/logging.h"
#include "gtest/gtest.h"
#include "opencv2/core.hpp"
#include "sensor/simulation/scenario.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

proto::SimulationOptions SiteFloor(double duration_s) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(resolver, "site_floor");
  CHECK(options.ok()) << options.status();
  options->set_duration_s(duration_s);
  return *options;
}

// Keeps everything in memory.
class RecordingSink : public SimulationSink {
 public:
  absl::Status OnLaserScan(const SimulatedLaserScan& scan) override {
    scans.push_back(scan);
    return absl::OkStatus();
  }
  absl::Status OnImu(const ImuData& imu) override {
    imus.push_back(imu);
    return absl::OkStatus();
  }
  absl::Status OnThermalImage(const ThermalImage& image,
                              const CameraCalibration& calibration) override {
    images.push_back(image);
    calibrations.push_back(calibration);
    return absl::OkStatus();
  }
  absl::Status OnGroundTruth(common::Time time,
                             const common::Rigid3d& pose) override {
    poses.push_back({time, pose});
    return absl::OkStatus();
  }
  std::vector<SimulatedLaserScan> scans;
  std::vector<ImuData> imus;
  std::vector<ThermalImage> images;
  std::vector<CameraCalibration> calibrations;
  std::vector<std::pair<common::Time, common::Rigid3d>> poses;
};

class SimulatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto simulator = Simulator::Create(SiteFloor(20.), 42, /*num_threads=*/2);
    CHECK(simulator.ok()) << simulator.status();
    simulator_ = simulator->release();
    sink_ = new RecordingSink;
    CHECK(simulator_->Run(sink_).ok());
  }
  static void TearDownTestSuite() {
    delete simulator_;
    delete sink_;
  }
  static Simulator* simulator_;
  static RecordingSink* sink_;
};
Simulator* SimulatorTest::simulator_ = nullptr;
RecordingSink* SimulatorTest::sink_ = nullptr;

TEST_F(SimulatorTest, CountsAndStampsFollowTheRates) {
  EXPECT_EQ(sink_->scans.size(), 400u);   // 20 s at 20 Hz
  EXPECT_EQ(sink_->imus.size(), 4000u);   // 200 Hz
  EXPECT_EQ(sink_->images.size(), 174u);  // ceil(20 * 8.7)
  EXPECT_EQ(sink_->poses.size(), 4000u);
  // 2026-06-01T08:00:00Z plus 24 h since the pour.
  EXPECT_EQ(common::ToNanoseconds(sink_->scans.front().time),
            (1780300800LL + 24 * 3600) * 1000000000LL);
  EXPECT_EQ(sink_->scans[1].time - sink_->scans[0].time,
            common::FromSeconds(0.05));
  EXPECT_EQ(sink_->scans.front().ranges.size(), 1081u);
  for (const auto& imu : sink_->imus) EXPECT_FALSE(imu.orientation.has_value());
  EXPECT_EQ(sink_->images.front().pixels.type(), CV_16UC1);
  EXPECT_EQ(sink_->images.front().pixels.cols, 160);
  EXPECT_EQ(sink_->images.front().pixels.rows, 120);
}

TEST_F(SimulatorTest, ImuAtRestMeasuresGravity) {
  // The first 2 s are standstill: mean specific force is g along the tilted
  // laser z axis, plus the bias.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& imu : sink_->imus) {
    if (imu.time - sink_->imus.front().time > common::FromSeconds(1.5)) break;
    mean += imu.linear_acceleration;
    ++n;
  }
  mean /= n;
  const common::Rigid3d pose =
      simulator_->WorldFromLaser(sink_->imus.front().time);
  const Eigen::Vector3d expected =
      pose.rotation().conjugate() * Eigen::Vector3d(0., 0., kStandardGravity) +
      simulator_->imu().accelerometer_bias();
  EXPECT_LT((mean - expected).norm(), 0.02);
}

TEST_F(SimulatorTest, ImuIntegratesToTheTrajectory) {
  // Gyro z integrated over the run (bias removed) matches the true yaw change.
  double yaw = 0.;
  for (size_t i = 1; i < sink_->imus.size(); ++i) {
    yaw += (sink_->imus[i].angular_velocity.z() -
            simulator_->imu().gyroscope_bias().z()) *
           0.005;
  }
  const double true_yaw = common::NormalizeAngleDifference(
      simulator_->WorldFromLaser(sink_->imus.back().time).yaw() -
      simulator_->WorldFromLaser(sink_->imus.front().time).yaw());
  EXPECT_NEAR(common::NormalizeAngleDifference(yaw), true_yaw, 0.02);
}

TEST_F(SimulatorTest, ScanPointsLieOnTheSceneSurfaces) {
  int points = 0, dropouts = 0, far = 0;
  double sum_squared = 0.;
  const double noise = simulator_->options().laser().range_noise_stddev();
  for (size_t s = 0; s < sink_->scans.size(); s += 10) {
    const SimulatedLaserScan& scan = sink_->scans[s];
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      const float r = scan.ranges[i];
      if (std::isnan(r)) ++dropouts;
      if (!std::isfinite(r)) continue;
      // Re-project with the ground-truth pose at the beam's own time.
      const common::Time t =
          scan.time + common::FromSeconds(i * scan.time_increment);
      const double angle = scan.angle_min + i * scan.angle_increment;
      const Eigen::Vector3d point =
          simulator_->WorldFromLaser(t) *
          Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.);
      const double distance =
          simulator_->scene().DistanceToNearestSurface(point);
      // Off a surface by the range noise along the beam, so the distance to it
      // is at most |noise| (less at grazing incidence).
      EXPECT_LT(distance, 5. * noise) << "scan " << s << " beam " << i;
      sum_squared += distance * distance;
      ++points;
      if (r > 5.) ++far;
    }
  }
  EXPECT_GT(points, 20000);
  EXPECT_GT(far, 1000);
  EXPECT_LT(std::sqrt(sum_squared / points), 1.2 * noise);
  EXPECT_GT(dropouts, 0);
}

TEST_F(SimulatorTest, PixelsMatchTheWallTruth) {
  const std::vector<FaceId> faces = simulator_->SeenConcreteFaces();
  ASSERT_FALSE(faces.empty());
  const double spacing = simulator_->options().wall_truth_spacing();
  const std::vector<WallTruthPoint> truth =
      simulator_->SampleFaces(faces, spacing);
  ASSERT_GT(truth.size(), 10000u);
  // Nearest truth sample by hashing positions into 5 cm cells.
  std::unordered_map<int64_t, std::vector<int>> cells;
  const auto key = [&](const Eigen::Vector3d& p) {
    const int64_t x = static_cast<int64_t>(std::floor(p.x() / spacing));
    const int64_t y = static_cast<int64_t>(std::floor(p.y() / spacing));
    const int64_t z = static_cast<int64_t>(std::floor(p.z() / spacing));
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  for (size_t i = 0; i < truth.size(); ++i) {
    cells[key(truth[i].position.cast<double>())].push_back(static_cast<int>(i));
  }
  const ThermalCameraModel& camera = simulator_->camera();
  int compared = 0, close = 0;
  for (size_t f = 0; f < sink_->images.size(); f += 20) {
    const ThermalImage& image = sink_->images[f];
    const common::Rigid3d world_from_camera =
        simulator_->WorldFromLaser(image.time) * camera.laser_from_camera();
    for (int v = 0; v < image.pixels.rows; v += 3) {
      for (int u = 0; u < image.pixels.cols; u += 3) {
        const Eigen::Vector3d direction =
            world_from_camera.rotation() * camera.PixelRay(u, v);
        const auto hit = simulator_->scene().CastRay(
            world_from_camera.translation(), direction, 1000., false);
        if (!hit.has_value() || hit->material != Material::kConcrete) continue;
        // The nearest truth sample within the 27 neighbouring cells.
        double best = 1e9;
        float best_temperature = 0.f;
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dz = -1; dz <= 1; ++dz) {
              const auto it = cells.find(
                  key(hit->point + spacing * Eigen::Vector3d(dx, dy, dz)));
              if (it == cells.end()) continue;
              for (const int i : it->second) {
                const double d =
                    (truth[i].position.cast<double>() - hit->point).norm();
                if (d < best) {
                  best = d;
                  best_temperature = truth[i].temperature;
                }
              }
            }
          }
        }
        if (best > spacing) continue;  // a face not in the truth
        const double decoded =
            image.pixels.at<uint16_t>(v, u) / 100. - kZeroCelsiusInKelvin;
        ++compared;
        if (std::abs(decoded - best_temperature) < 0.3) ++close;
      }
    }
  }
  EXPECT_GT(compared, 2000);
  // Noise (50 mK) and the 5 cm sampling of the texture leave a few tenths of a
  // degree; only pixels at window-frame edges differ more.
  EXPECT_GT(close, 0.97 * compared) << close << " of " << compared;
}

TEST(SimulatorDeterminismTest, SameSeedSameDataOtherSeedOtherNoise) {
  const proto::SimulationOptions options = SiteFloor(1.);
  RecordingSink a, b, c;
  // Same seed, with and without worker threads: the same data.
  ASSERT_TRUE((*Simulator::Create(options, 5, 0))->Run(&a).ok());
  ASSERT_TRUE((*Simulator::Create(options, 5, 2))->Run(&b).ok());
  ASSERT_TRUE((*Simulator::Create(options, 6))->Run(&c).ok());
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (size_t i = 0; i < a.scans.size(); ++i) {
    for (size_t j = 0; j < a.scans[i].ranges.size(); ++j) {
      const float x = a.scans[i].ranges[j], y = b.scans[i].ranges[j];
      EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y)));
    }
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(cv::norm(a.images[i].pixels, b.images[i].pixels, cv::NORM_L1),
              0.);
  }
  ASSERT_EQ(a.imus.size(), b.imus.size());
  EXPECT_EQ(a.imus.back().linear_acceleration,
            b.imus.back().linear_acceleration);
  EXPECT_GT(cv::norm(a.images[0].pixels, c.images[0].pixels, cv::NORM_L1), 0.);
  EXPECT_NE(a.imus[0].linear_acceleration, c.imus[0].linear_acceleration);
}

TEST(SimulatorTemperatureTest, HydrationGivesAConsistentLaterState) {
  proto::SimulationOptions options = SiteFloor(1.);
  const Scene scene(options.site());
  const TemperatureField day1(options, &scene, 24.);
  const TemperatureField day3(options, &scene, 72.);
  // The gamma-shaped pulse peaks at hydration_peak_hours with its full rise.
  EXPECT_NEAR(day1.HydrationRise(options.temperature().hydration_peak_hours()),
              options.temperature().hydration_peak_rise(), 1e-12);
  EXPECT_EQ(day1.HydrationRise(-1.), 0.);
  EXPECT_LT(day1.HydrationRise(72.), day1.HydrationRise(24.));
  // A point on the south facade: the same spatial pattern on both days,
  // offset by the difference in hydration heat.
  const auto hit = scene.CastRay(Eigen::Vector3d(10., 3., 1.),
                                 -Eigen::Vector3d::UnitY(), 30., false);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(day1.Temperature(*hit) - day3.Temperature(*hit),
              day1.HydrationRise(24.) - day1.HydrationRise(72.), 1e-9);
}

TEST(SimulatorTemperatureTest, SunFacingWallsAndWindowFramesAreWarmer) {
  proto::SimulationOptions options = SiteFloor(1.);
  options.mutable_temperature()->set_texture_amplitude(0.);
  options.mutable_temperature()->clear_patches();
  const Scene scene(options.site());
  const TemperatureField field(options, &scene, 24.);
  // The south facade (sun exposure 1, sun at -60 degrees) against a partition.
  const auto south = scene.CastRay(Eigen::Vector3d(23.5, 3., 0.5),
                                   -Eigen::Vector3d::UnitY(), 30., false);
  const auto partition = scene.CastRay(Eigen::Vector3d(23.5, 12., 0.5),
                                       Eigen::Vector3d::UnitY(), 30., false);
  ASSERT_TRUE(south.has_value() && partition.has_value());
  const double sun =
      options.temperature().sun_gain() * std::sin(common::DegToRad(60.));
  // The partition was poured 12 h later.
  EXPECT_NEAR(field.Temperature(*south) - field.Temperature(*partition),
              sun + field.HydrationRise(24.) - field.HydrationRise(12.), 1e-9);
  // Just beside a window (x 2 to 3.5 on the south facade) the frame band is
  // hotter than the wall further away.
  const auto frame = scene.CastRay(Eigen::Vector3d(1.96, 3., 1.5),
                                   -Eigen::Vector3d::UnitY(), 30., false);
  const auto wall = scene.CastRay(Eigen::Vector3d(1.5, 3., 1.5),
                                  -Eigen::Vector3d::UnitY(), 30., false);
  ASSERT_TRUE(frame.has_value() && wall.has_value());
  EXPECT_NEAR(field.Temperature(*frame) - field.Temperature(*wall),
              options.temperature().window_frame_excess(), 1e-9);
  const auto glass = scene.CastRay(Eigen::Vector3d(2.7, 3., 1.5),
                                   -Eigen::Vector3d::UnitY(), 30., false);
  ASSERT_TRUE(glass.has_value());
  EXPECT_EQ(glass->material, Material::kGlass);
  EXPECT_EQ(field.Temperature(*glass), options.temperature().glass());
}

}  // namespace
}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
