// `thermal_slam simulate` end to end: the bag is read back by Python's rosbag
// (an independent implementation), and the ground truth written next to it is
// consistent with the sensor data in the bag.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "common/lua_configuration.h"
#include "common/transform_proto.h"
#include "glog/logging.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/ply_writer.h"
#include "io/tum_trajectory.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/camera_model.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/scene.h"
#include "sensor/simulation/temperature_field.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

const std::string kShipped =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";
const std::string kInspect = "/usr/bin/python3 " +
                             std::string(THERMAL_SLAM_SOURCE_DIR) +
                             "/tests/python/inspect_bag.py";
constexpr double kDuration = 8.;
constexpr int64_t kStartNs = (1780300800LL + 24 * 3600) * 1000000000LL;

// Python's output only (its warnings on stderr are dropped).
std::vector<std::string> Inspect(const std::string& arguments) {
  const auto result = testing::RunCommand("{ " + kInspect + " " + arguments +
                                          " 2>/dev/null; }");
  EXPECT_EQ(result.exit_code, 0) << arguments << "\n" << result.output;
  return absl::StrSplit(result.output, '\n', absl::SkipEmpty());
}

std::vector<std::string> Words(const std::string& line) {
  return absl::StrSplit(line, ' ', absl::SkipEmpty());
}

double Number(const std::string& word) {
  if (word == "nan") return std::nan("");
  if (word == "inf") return INFINITY;
  if (word == "-inf") return -INFINITY;
  double value = 0.;
  EXPECT_TRUE(absl::SimpleAtod(word, &value)) << word;
  return value;
}

common::Rigid3d PoseAt(const std::vector<io::TimedPose>& poses,
                       common::Time t) {
  const auto it = std::lower_bound(
      poses.begin(), poses.end(), t,
      [](const io::TimedPose& p, common::Time time) { return p.time < time; });
  if (it == poses.begin()) return it->pose;
  if (it == poses.end()) return poses.back().pose;
  const auto& before = *(it - 1);
  const double f = common::ToSeconds(t - before.time) /
                   common::ToSeconds(it->time - before.time);
  return common::Interpolate(before.pose, it->pose, f);
}

class SimulateCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new std::string(testing::MakeTemporaryDirectory("simulate"));
    result_ = new testing::ProgramResult(testing::RunThermalSlam(
        "simulate --scenario=site_floor --seed=3 --duration_s=8 --output_dir=" +
        *directory_));
    auto scenario = sensor::simulation::LoadScenario(
        common::ConfigurationFileResolver({kShipped}), "site_floor");
    CHECK(scenario.ok()) << scenario.status();
    scenario_ = new proto::SimulationOptions(*scenario);
    scene_ = new sensor::simulation::Scene(scenario_->site());
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete scenario_;
    delete result_;
    delete directory_;
  }
  static std::string Bag() { return *directory_ + "/site_floor.bag"; }

  static std::string* directory_;
  static testing::ProgramResult* result_;
  static proto::SimulationOptions* scenario_;
  static sensor::simulation::Scene* scene_;
};
std::string* SimulateCommandTest::directory_ = nullptr;
testing::ProgramResult* SimulateCommandTest::result_ = nullptr;
proto::SimulationOptions* SimulateCommandTest::scenario_ = nullptr;
sensor::simulation::Scene* SimulateCommandTest::scene_ = nullptr;

TEST_F(SimulateCommandTest, PrintsASummary) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  EXPECT_THAT(result_->output,
              HasSubstr("160 scans, 1600 IMU readings, 70 thermal images"));
  EXPECT_THAT(result_->output, HasSubstr("wall time"));
}

TEST_F(SimulateCommandTest, PythonRosbagReadsTopicsTypesCountsAndRates) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  struct Expected {
    std::string type;
    int count;
    double rate;
    std::string frame;
  };
  const std::map<std::string, Expected> expected = {
      {"/scan", {"sensor_msgs/LaserScan", 160, 20., "laser"}},
      {"/imu", {"sensor_msgs/Imu", 1600, 200., "laser"}},
      {"/thermal/image_raw",
       {"sensor_msgs/Image", 70, 8.7, "thermal_camera_optical"}},
      {"/thermal/camera_info",
       {"sensor_msgs/CameraInfo", 70, 8.7, "thermal_camera_optical"}},
  };
  const std::vector<std::string> lines = Inspect("summary " + Bag());
  ASSERT_EQ(lines.size(), expected.size());
  for (const std::string& line : lines) {
    const std::vector<std::string> w = Words(line);
    ASSERT_EQ(w.size(), 7u) << line;
    ASSERT_TRUE(expected.count(w[0])) << line;
    const Expected& e = expected.at(w[0]);
    EXPECT_EQ(w[1], e.type) << line;
    EXPECT_EQ(std::stoi(w[2]), e.count) << line;
    EXPECT_NEAR(Number(w[3]), e.rate, 1e-6) << line;
    EXPECT_EQ(std::stoll(w[4]), kStartNs) << line;
    EXPECT_EQ(w[6], e.frame) << line;
  }
  // The sensor defaults match the robot file the SLAM side reads.
  const std::vector<std::string> info =
      Inspect("camera_info " + Bag() + " /thermal/camera_info");
  ASSERT_EQ(info.size(), 1u);
  const std::vector<std::string> w = Words(info[0]);
  EXPECT_EQ(w[0], "160");
  EXPECT_EQ(w[1], "120");
  EXPECT_EQ(w[2], "plumb_bob");
  // fx from the 57 degree horizontal field of view.
  EXPECT_NEAR(Number(w[4]), 80. / std::tan(common::DegToRad(28.5)), 1e-9);
}

TEST_F(SimulateCommandTest, GroundTruthIsTheLaserPoseAtTwoHundredHertz) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const auto poses = io::ReadTumTrajectory(*directory_ + "/ground_truth.tum");
  ASSERT_TRUE(poses.ok()) << poses.status();
  ASSERT_EQ(poses->size(), 1600u);
  EXPECT_EQ(common::ToNanoseconds(poses->front().time), kStartNs);
  for (size_t i = 1; i < poses->size(); ++i) {
    EXPECT_EQ((*poses)[i].time - (*poses)[i - 1].time,
              common::FromSeconds(0.005));
  }
  for (const auto& pose : *poses) {
    const Eigen::Vector3d& t = pose.pose.translation();
    // 0.40 m above the floor along its normal (slopes of a few degrees).
    EXPECT_NEAR(t.z() - scene_->floor().Height(t.head<2>()), 0.40, 0.002);
  }
}

TEST_F(SimulateCommandTest, ScansReprojectedWithGroundTruthLieOnTheWalls) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const auto poses = io::ReadTumTrajectory(*directory_ + "/ground_truth.tum");
  ASSERT_TRUE(poses.ok()) << poses.status();
  const std::vector<std::string> scans =
      Inspect("scans " + Bag() + " /scan 10");
  ASSERT_EQ(scans.size(), 16u);
  const double noise = scenario_->laser().range_noise_stddev();
  int points = 0, invalid = 0;
  double sum_squared = 0.;
  for (const std::string& line : scans) {
    const std::vector<std::string> w = Words(line);
    ASSERT_EQ(w.size(), 6u + 1081u);
    const common::Time stamp = common::FromNanoseconds(std::stoll(w[0]));
    const double angle_min = Number(w[1]), increment = Number(w[2]),
                 time_increment = Number(w[3]);
    for (size_t i = 0; i + 6 < w.size(); ++i) {
      const double r = Number(w[i + 6]);
      if (!std::isfinite(r)) {
        ++invalid;
        continue;
      }
      const double angle = angle_min + i * increment;
      const common::Rigid3d pose =
          PoseAt(*poses, stamp + common::FromSeconds(i * time_increment));
      const Eigen::Vector3d point =
          pose * Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.);
      const double distance = scene_->DistanceToNearestSurface(point);
      EXPECT_LT(distance, 5. * noise) << line.substr(0, 20) << " beam " << i;
      sum_squared += distance * distance;
      ++points;
    }
  }
  EXPECT_GT(points, 10000);
  EXPECT_LT(std::sqrt(sum_squared / points), 1.5 * noise);
  EXPECT_GT(invalid, 0);  // dropouts are in the bag as NaN
}

TEST_F(SimulateCommandTest, ThermalPixelsMatchWallTruthPly) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const auto poses = io::ReadTumTrajectory(*directory_ + "/ground_truth.tum");
  ASSERT_TRUE(poses.ok()) << poses.status();
  const auto ply = io::ReadPly(*directory_ + "/wall_truth.ply");
  ASSERT_TRUE(ply.ok()) << ply.status();
  const auto* xs = ply->FloatProperty("x");
  const auto* ys = ply->FloatProperty("y");
  const auto* zs = ply->FloatProperty("z");
  const auto* temperatures = ply->FloatProperty("temperature");
  ASSERT_TRUE(xs && ys && zs && temperatures);
  ASSERT_GT(ply->num_vertices(), 10000u);
  const double spacing = scenario_->wall_truth_spacing();
  const auto key = [&](const Eigen::Vector3d& p) {
    return (static_cast<int64_t>(std::floor(p.x() / spacing)) * 73856093) ^
           (static_cast<int64_t>(std::floor(p.y() / spacing)) * 19349663) ^
           (static_cast<int64_t>(std::floor(p.z() / spacing)) * 83492791);
  };
  std::unordered_map<int64_t, std::vector<size_t>> cells;
  for (size_t i = 0; i < ply->num_vertices(); ++i) {
    cells[key(Eigen::Vector3d((*xs)[i], (*ys)[i], (*zs)[i]))].push_back(i);
  }
  // The camera as the SLAM side knows it: intrinsics from the bag's
  // CameraInfo, extrinsics from sim_robot.lua.
  const std::vector<std::string> info =
      Words(Inspect("camera_info " + Bag() + " /thermal/camera_info").at(0));
  sensor::CameraCalibration calibration;
  calibration.width = std::stoi(info[0]);
  calibration.height = std::stoi(info[1]);
  calibration.distortion_model = sensor::DistortionModel::kPlumbBob;
  for (int i = 0; i < 9; ++i) calibration.K(i / 3, i % 3) = Number(info[4 + i]);
  for (size_t i = 13; i < info.size(); ++i) {
    calibration.distortion_coefficients.push_back(Number(info[i]));
  }
  const auto camera = sensor::CameraModel::Create(calibration);
  ASSERT_TRUE(camera.ok()) << camera.status();
  proto::ThermalSlamOptions robot;
  const absl::Status robot_status = common::LoadLuaConfiguration(
      common::ConfigurationFileResolver({kShipped}), "sim_robot.lua", &robot);
  ASSERT_TRUE(robot_status.ok()) << robot_status;
  const common::Rigid3d laser_from_camera =
      common::ToRigid3(robot.sensors().thermal_camera().laser_from_camera());

  int compared = 0, close = 0;
  for (const int index : {5, 35, 65}) {
    const std::vector<std::string> image = Inspect(
        "image " + Bag() + " /thermal/image_raw " + std::to_string(index));
    ASSERT_EQ(image.size(), 2u);
    const std::vector<std::string> header = Words(image[0]);
    const std::vector<std::string> pixels = Words(image[1]);
    const int width = std::stoi(header[1]), height = std::stoi(header[2]);
    ASSERT_EQ(pixels.size(), static_cast<size_t>(width * height));
    const common::Rigid3d world_from_camera =
        PoseAt(*poses, common::FromNanoseconds(std::stoll(header[0]))) *
        laser_from_camera;
    for (int v = 0; v < height; v += 2) {
      for (int u = 0; u < width; u += 2) {
        const Eigen::Vector3d ray = world_from_camera.rotation() *
                                    camera->Unproject(Eigen::Vector2d(u, v));
        const auto hit =
            scene_->CastRay(world_from_camera.translation(), ray, 1000., false);
        if (!hit.has_value() ||
            hit->material != sensor::simulation::Material::kConcrete) {
          continue;
        }
        double best = 1e9;
        double truth = 0.;
        for (int d = 0; d < 27; ++d) {
          const Eigen::Vector3d probe =
              hit->point +
              spacing * Eigen::Vector3d(d % 3 - 1, (d / 3) % 3 - 1, d / 9 - 1);
          const auto it = cells.find(key(probe));
          if (it == cells.end()) continue;
          for (const size_t i : it->second) {
            const double distance =
                (Eigen::Vector3d((*xs)[i], (*ys)[i], (*zs)[i]) - hit->point)
                    .norm();
            if (distance < best) {
              best = distance;
              truth = (*temperatures)[i];
            }
          }
        }
        if (best > spacing) continue;
        const double decoded =
            std::stoi(pixels[static_cast<size_t>(v) * width + u]) / 100. -
            273.15;
        ++compared;
        if (std::abs(decoded - truth) < 0.3) ++close;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(close, 0.95 * compared) << close << " of " << compared;
}

TEST_F(SimulateCommandTest, LaterSessionSeesTheSameSiteWithLessHydrationHeat) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const std::string later = testing::MakeTemporaryDirectory("simulate_later");
  const auto run = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=4 --duration_s=8 "
      "--hours_since_pour=72 --output_dir=" +
      later);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<std::string> lines =
      Inspect("summary " + later + "/site_floor.bag");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(std::stoll(Words(lines[0])[4]),
            kStartNs + 48LL * 3600 * 1000000000LL);
  const auto day1 = io::ReadPly(*directory_ + "/wall_truth.ply");
  const auto day3 = io::ReadPly(later + "/wall_truth.ply");
  ASSERT_TRUE(day1.ok() && day3.ok());
  ASSERT_TRUE(day1->FloatProperty("age_hours") != nullptr);
  // Truth point -> (temperature, age of its concrete).
  std::map<std::tuple<float, float, float>, std::pair<float, float>> first;
  for (size_t i = 0; i < day1->num_vertices(); ++i) {
    first[{(*day1->FloatProperty("x"))[i], (*day1->FloatProperty("y"))[i],
           (*day1->FloatProperty("z"))[i]}] = {
        (*day1->FloatProperty("temperature"))[i],
        (*day1->FloatProperty("age_hours"))[i]};
  }
  // The resolved scenario is beside the data.
  EXPECT_THAT(testing::ReadFileOrEmpty(later + "/scenario.pbtxt"),
              HasSubstr("hours_since_pour: 72"));
  // Every wall cools by the drop of its own hydration heat (one value per pour
  // time); the texture, patches and frames stay where they were.
  const sensor::simulation::TemperatureField field(*scenario_, scene_, 0.);
  std::vector<double> drops;
  for (const double offset : {0., -6., -12.}) {
    drops.push_back(field.HydrationRise(72. + offset) -
                    field.HydrationRise(24. + offset));
  }
  int matched = 0;
  for (size_t i = 0; i < day3->num_vertices(); ++i) {
    const auto it = first.find({(*day3->FloatProperty("x"))[i],
                                (*day3->FloatProperty("y"))[i],
                                (*day3->FloatProperty("z"))[i]});
    if (it == first.end()) continue;
    ++matched;
    const double drop =
        (*day3->FloatProperty("temperature"))[i] - it->second.first;
    double nearest = 1e9;
    for (const double expected : drops)
      nearest = std::min(nearest, std::abs(drop - expected));
    EXPECT_LT(nearest, 1e-3) << drop;
    // age_hours gives the truth at any age: only hydration changes.
    const double age1 = it->second.second;
    const double age3 = (*day3->FloatProperty("age_hours"))[i];
    EXPECT_NEAR(age3 - age1, 48., 1e-3);
    EXPECT_NEAR(drop, field.HydrationRise(age3) - field.HydrationRise(age1),
                1e-3);
  }
  EXPECT_GT(matched, 10000);
}

TEST(SimulateCommandErrorsTest, BadArgumentsAreClearErrors) {
  const std::string directory =
      testing::MakeTemporaryDirectory("simulate_errors");
  const auto unknown = testing::RunThermalSlam(
      "simulate --scenario=no_such_site --output_dir=" + directory);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_THAT(unknown.output, HasSubstr("scenarios/no_such_site.lua"));
  const auto no_output =
      testing::RunThermalSlam("simulate --scenario=corridor");
  EXPECT_EQ(no_output.exit_code, 1);
  EXPECT_THAT(no_output.output, HasSubstr("--output_dir is required"));
  const auto negative = testing::RunThermalSlam(
      "simulate --scenario=corridor --duration_s=-1 --output_dir=" + directory);
  EXPECT_EQ(negative.exit_code, 1);
  EXPECT_THAT(negative.output, HasSubstr("--duration_s must be > 0"));
}

}  // namespace
}  // namespace thermal_slam
