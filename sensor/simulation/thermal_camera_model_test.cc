#include "sensor/simulation/thermal_camera_model.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "common/math.h"
#include "common/transform_proto.h"
#include "glog/logging.h"
#include "gtest/gtest.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/simulator.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// One centikelvin: the 16UC1 encoding's step.
constexpr double kQuantum = 0.01;

// site_floor without noise, the camera ideal.
proto::SimulationOptions Ideal() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(resolver, "site_floor");
  CHECK(options.ok()) << options.status();
  options->set_duration_s(30.);
  options->mutable_thermal_camera()->set_netd_kelvin(0.);
  return *options;
}

// The same, with the neutral realism of scenario_defaults.lua (CAMERA_REALISM)
// to change.
proto::SimulationOptions Neutral() {
  proto::SimulationOptions options = Ideal();
  proto::SimCameraRealismOptions* r =
      options.mutable_thermal_camera()->mutable_realism();
  r->set_gain(1.);
  proto::SimEmissivityOptions* e = r->mutable_emissivity();
  for (auto set : {&proto::SimEmissivityOptions::set_concrete,
                   &proto::SimEmissivityOptions::set_glass,
                   &proto::SimEmissivityOptions::set_obstacle,
                   &proto::SimEmissivityOptions::set_floor,
                   &proto::SimEmissivityOptions::set_ceiling}) {
    (e->*set)(1.);
  }
  r->set_reflected_temperature_celsius(20.);
  return options;
}

// Celsius of every pixel of the frame stamped 'elapsed' s after the start,
// and the face each pixel looked at.
struct Frame {
  common::Time time;
  std::vector<double> celsius;
  std::vector<FaceId> faces;
  int width = 0;
  int height = 0;
  double at(int u, int v) const {
    return celsius[static_cast<size_t>(v) * width + u];
  }
};

Frame Render(const proto::SimulationOptions& options, double elapsed) {
  absl::StatusOr<std::unique_ptr<Simulator>> simulator =
      Simulator::Create(options, /*seed=*/7);
  CHECK(simulator.ok()) << simulator.status();
  std::mt19937_64 random(1);
  Frame frame;
  const ThermalImage image =
      (*simulator)
          ->camera()
          .Render((*simulator)->start_time(), elapsed, &random, &frame.faces);
  frame.time = image.time;
  frame.width = image.pixels.cols;
  frame.height = image.pixels.rows;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      frame.celsius.push_back(image.pixels.at<uint16_t>(v, u) / 100. -
                              kZeroCelsiusInKelvin);
    }
  }
  return frame;
}

TEST(ThermalCameraModelTest, NeutralRealismRendersTheIdealImage) {
  const Frame ideal = Render(Ideal(), 5.);
  const Frame neutral = Render(Neutral(), 5.);
  EXPECT_EQ(ideal.celsius, neutral.celsius);
  EXPECT_EQ(ideal.time, neutral.time);
}

TEST(ThermalCameraModelTest, OffsetAndGainShiftEveryPixel) {
  proto::SimulationOptions options = Neutral();
  options.mutable_thermal_camera()->mutable_realism()->set_offset_celsius(3.);
  options.mutable_thermal_camera()->mutable_realism()->set_gain(1.02);
  const Frame ideal = Render(Ideal(), 5.);
  const Frame real = Render(options, 5.);
  for (size_t i = 0; i < ideal.celsius.size(); ++i) {
    ASSERT_NEAR(real.celsius[i], 1.02 * ideal.celsius[i] + 3., 1.5 * kQuantum)
        << "pixel " << i;
  }
}

TEST(ThermalCameraModelTest, VignettingIsLargestAtTheCorners) {
  proto::SimulationOptions options = Neutral();
  options.mutable_thermal_camera()
      ->mutable_realism()
      ->set_vignetting_corner_celsius(0.5);
  const Frame ideal = Render(Ideal(), 5.);
  const Frame real = Render(options, 5.);
  const int w = ideal.width, h = ideal.height;
  const auto excess = [&](int u, int v) {
    return real.at(u, v) - ideal.at(u, v);
  };
  for (const auto& [u, v] :
       {std::pair<int, int>{0, 0}, {w - 1, 0}, {0, h - 1}, {w - 1, h - 1}}) {
    EXPECT_NEAR(excess(u, v), 0.5, 1.5 * kQuantum) << u << ", " << v;
  }
  EXPECT_NEAR(excess(w / 2, h / 2), 0., 1.5 * kQuantum);
  // Halfway to a corner: a quarter (quadratic in the radius).
  EXPECT_NEAR(excess(w / 4, h / 4), 0.125, 0.02);
  EXPECT_LT(excess(w / 2, 0), excess(0, 0));
}

TEST(ThermalCameraModelTest, FlatFieldStepsAtTheIntervalAndDriftIsLinear) {
  proto::SimulationOptions options = Neutral();
  proto::SimCameraRealismOptions* r =
      options.mutable_thermal_camera()->mutable_realism();
  r->set_flat_field_interval_s(10.);
  r->set_flat_field_max_step_celsius(0.3);
  absl::StatusOr<std::unique_ptr<Simulator>> simulator =
      Simulator::Create(options, 7);
  ASSERT_TRUE(simulator.ok()) << simulator.status();
  const ThermalCameraModel& camera = (*simulator)->camera();
  // 30 s: steps at 10 and 20 s, constant in between.
  EXPECT_EQ(camera.FlatFieldOffset(0.), 0.);
  EXPECT_EQ(camera.FlatFieldOffset(9.99), 0.);
  const double first = camera.FlatFieldOffset(10.);
  EXPECT_NE(first, 0.);
  EXPECT_LE(std::abs(first), 0.3);
  EXPECT_EQ(camera.FlatFieldOffset(19.99), first);
  const double second = camera.FlatFieldOffset(20.);
  EXPECT_NE(second, first);
  EXPECT_LE(std::abs(second - first), 0.3);
  // The robot stands still for the first 2 s: a step at 1 s is the only
  // change between frames at 0.9 s and 1.1 s. (Steps of up to 10 degC: seed
  // 7's first draw is then well above the encoding's 0.01 degC.)
  r->set_flat_field_interval_s(1.);
  r->set_flat_field_max_step_celsius(10.);
  absl::StatusOr<std::unique_ptr<Simulator>> stepped =
      Simulator::Create(options, 7);
  ASSERT_TRUE(stepped.ok());
  const double step = (*stepped)->camera().FlatFieldOffset(1.);
  ASSERT_GT(std::abs(step), 2. * kQuantum);
  const Frame before = Render(options, 0.9);
  const Frame after = Render(options, 1.1);
  for (size_t i = 0; i < before.celsius.size(); ++i) {
    ASSERT_NEAR(after.celsius[i] - before.celsius[i], step, 1.5 * kQuantum);
  }
  // Drift: 0.5 degC per 10 min is 0.05 degC after 60 s.
  r->set_flat_field_interval_s(0.);
  r->set_drift_celsius_per_10_min(0.5);
  absl::StatusOr<std::unique_ptr<Simulator>> drifting =
      Simulator::Create(options, 7);
  ASSERT_TRUE(drifting.ok());
  EXPECT_NEAR((*drifting)->camera().Reading(20., 80, 60, 60.) - 20., 0.05,
              1e-12);
}

TEST(ThermalCameraModelTest, TimeOffsetStampsAfterTheExposure) {
  proto::SimulationOptions options = Neutral();
  // 62.5 ms (a binary fraction: 10 s - 62.5 ms is exact).
  options.mutable_thermal_camera()->mutable_realism()->set_time_offset_s(
      0.0625);
  // At 10 s the robot drives: the image stamped 10 s is the ideal camera's
  // image at 9.9375 s, and differs from the ideal one at 10 s.
  const Frame real = Render(options, 10.);
  const Frame exposed = Render(Ideal(), 9.9375);
  const Frame stamped = Render(Ideal(), 10.);
  EXPECT_EQ(real.time, stamped.time);
  EXPECT_EQ(real.time - exposed.time, common::FromSeconds(0.0625));
  EXPECT_EQ(real.celsius, exposed.celsius);
  EXPECT_NE(real.celsius, stamped.celsius);
}

TEST(ThermalCameraModelTest, EmissivityMixesInTheReflectedRadiance) {
  // Hand computation: a 30 degC surface of emissivity 0.93 before 15 degC
  // surroundings: (0.93 * 303.15^4 + 0.07 * 288.15^4)^(1/4) = 302.17066 K,
  // 0.98 degC below the surface.
  const double by_hand =
      std::pow(0.93 * std::pow(303.15, 4) + 0.07 * std::pow(288.15, 4), 0.25);
  EXPECT_NEAR(by_hand, 302.17066, 1e-5);
  EXPECT_NEAR(ApparentTemperature(30., 0.93, 15.), by_hand - 273.15, 1e-9);
  EXPECT_NEAR(ApparentTemperature(30., 1., 15.), 30., 1e-9);
  EXPECT_NEAR(ApparentTemperature(15., 0.5, 15.), 15., 1e-9);

  proto::SimulationOptions options = Neutral();
  options.mutable_thermal_camera()
      ->mutable_realism()
      ->mutable_emissivity()
      ->set_concrete(0.93);
  options.mutable_thermal_camera()
      ->mutable_realism()
      ->set_reflected_temperature_celsius(15.);
  const Frame ideal = Render(Ideal(), 5.);
  const Frame real = Render(options, 5.);
  absl::StatusOr<std::unique_ptr<Simulator>> simulator =
      Simulator::Create(Ideal(), 7);
  ASSERT_TRUE(simulator.ok());
  int concrete = 0;
  for (size_t i = 0; i < ideal.celsius.size(); ++i) {
    const FaceId& face = ideal.faces[i];
    const bool is_concrete =
        face.box >= 0 &&
        (*simulator)->scene().boxes()[face.box].material == Material::kConcrete;
    const double expected =
        is_concrete ? ApparentTemperature(ideal.celsius[i], 0.93, 15.)
                    : ideal.celsius[i];
    ASSERT_NEAR(real.celsius[i], expected, 1.5 * kQuantum) << "pixel " << i;
    concrete += is_concrete ? 1 : 0;
  }
  EXPECT_GT(concrete, 1000);
}

TEST(ThermalCameraModelTest, MountingErrorMovesTheTrueCamera) {
  proto::SimulationOptions options = Neutral();
  proto::SimCameraRealismOptions* r =
      options.mutable_thermal_camera()->mutable_realism();
  r->mutable_mounting_error_translation()->set_x(0.05);
  r->mutable_mounting_error_translation()->set_z(-0.05);
  r->mutable_mounting_error_degrees()->set_z(2.);
  absl::StatusOr<std::unique_ptr<Simulator>> simulator =
      Simulator::Create(options, 7);
  ASSERT_TRUE(simulator.ok());
  const common::Rigid3d stated =
      common::ToRigid3(options.thermal_camera().laser_from_camera());
  const common::Rigid3d& truth = (*simulator)->camera().laser_from_camera();
  EXPECT_TRUE(truth.translation().isApprox(stated.translation() +
                                           Eigen::Vector3d(0.05, 0., -0.05)));
  // The optical axis (camera z) turned 2 degrees about the laser's z axis.
  const Eigen::Vector3d stated_axis =
      stated.rotation() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d true_axis = truth.rotation() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(common::RadToDeg(std::atan2(true_axis.y(), true_axis.x()) -
                               std::atan2(stated_axis.y(), stated_axis.x())),
              2., 1e-9);
  // The image is the ideal camera's at the true mounting.
  proto::SimulationOptions moved = Ideal();
  *moved.mutable_thermal_camera()->mutable_laser_from_camera() =
      common::ToProto(truth);
  EXPECT_EQ(Render(options, 5.).celsius, Render(moved, 5.).celsius);
  EXPECT_NE(Render(options, 5.).celsius, Render(Ideal(), 5.).celsius);
}

TEST(ThermalCameraModelTest, ScenarioValidationNamesTheRealismKey) {
  proto::SimulationOptions options = Neutral();
  options.mutable_thermal_camera()
      ->mutable_realism()
      ->mutable_emissivity()
      ->set_glass(1.5);
  const absl::Status status = ValidateScenario(options);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("thermal_camera.realism.emissivity.glass"),
            std::string::npos)
      << status;
  options = Neutral();
  options.mutable_thermal_camera()->mutable_realism()->set_gain(0.);
  EXPECT_NE(ValidateScenario(options).message().find("realism.gain"),
            std::string::npos);
}

TEST(ThermalCameraModelTest, TheRealCameraScenarioLoads) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(resolver, "site_floor_real_camera");
  ASSERT_TRUE(options.ok()) << options.status();
  ASSERT_TRUE(options->thermal_camera().has_realism());
  EXPECT_EQ(options->thermal_camera().realism().offset_celsius(), 3.);
  EXPECT_EQ(options->thermal_camera().realism().emissivity().concrete(), 0.93);
  EXPECT_EQ(options->thermal_camera().realism().emissivity().glass(), 1.);
  absl::StatusOr<proto::SimulationOptions> plain =
      LoadScenario(resolver, "site_floor");
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->thermal_camera().has_realism());
}

}  // namespace
}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
