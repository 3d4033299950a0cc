#include "thermal_slam/calibration/camera_correction.h"

#include "common/math.h"
#include "gtest/gtest.h"
#include "proto/simulation_options.pb.h"
#include "sensor/simulation/thermal_camera_model.h"

namespace thermal_slam {
namespace calibration {
namespace {

TEST(CameraCorrectionTest, RollPitchYawIsTheSimulatorsMountingError) {
  const common::Rigid3d stated(Eigen::Vector3d(0.05, 0., 0.10),
                               Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5));
  proto::SimCameraRealismOptions realism;
  realism.mutable_mounting_error_degrees()->set_x(2.);
  realism.mutable_mounting_error_degrees()->set_y(-2.);
  realism.mutable_mounting_error_degrees()->set_z(2.);
  realism.mutable_mounting_error_translation()->set_x(0.05);
  const common::Rigid3d truth =
      sensor::simulation::TrueLaserFromCamera(stated, realism);
  // The rotation vector of the simulator's error.
  const Eigen::AngleAxisd error(truth.rotation() * stated.rotation().inverse());
  CameraCorrection correction;
  const Eigen::Vector3d vector = error.angle() * error.axis();
  correction.rotation = {vector.x(), vector.y(), vector.z()};
  correction.translation = {0.05, 0., 0.};
  const Eigen::Vector3d rpy = CorrectionRollPitchYaw(correction);
  EXPECT_NEAR(common::RadToDeg(rpy.x()), 2., 1e-9);
  EXPECT_NEAR(common::RadToDeg(rpy.y()), -2., 1e-9);
  EXPECT_NEAR(common::RadToDeg(rpy.z()), 2., 1e-9);
  const common::Rigid3d corrected =
      CorrectedLaserFromCamera(stated, correction);
  EXPECT_TRUE(corrected.translation().isApprox(truth.translation(), 1e-12));
  EXPECT_NEAR(corrected.rotation().angularDistance(truth.rotation()), 0.,
              1e-12);
}

TEST(CameraCorrectionTest, ParametersInOrder) {
  CameraCorrection correction;
  for (int i = 0; i < kNumParameters; ++i) {
    ParameterValue(i, &correction) = i + 1.;
  }
  EXPECT_EQ(correction.rotation[2], 3.);
  EXPECT_EQ(correction.translation[0], 4.);
  EXPECT_EQ(correction.time_offset[0], 7.);
  EXPECT_STREQ(ParameterName(kTimeOffset), "time_offset");
  EXPECT_STREQ(ParameterName(kYaw), "yaw");
}

}  // namespace
}  // namespace calibration
}  // namespace thermal_slam
