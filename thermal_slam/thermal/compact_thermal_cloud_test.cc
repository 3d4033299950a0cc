#include "thermal_slam/thermal/compact_thermal_cloud.h"

#include <cmath>
#include <cstring>
#include <memory>

#include "gtest/gtest.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/thermal_projection_for_testing.h"

namespace thermal_slam {
namespace thermal {
namespace {

using testing::ExtrusionOptions;

proto::ThermalProjectionOptions ProjectionOptions() {
  return testing::ProjectionOptions(/*max_incidence_angle_deg=*/80.);
}

// 160 x 120, f = 100 px, looking along the laser's x axis, slightly turned
// and raised so that no value is round.
CameraProjector Camera() {
  sensor::CameraCalibration calibration;
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 100.3, 0., 80.1, 0., 100.3, 60.2, 0., 0., 1.;
  return *CameraProjector::Create(calibration);
}

common::Rigid3d CameraFromNode() {
  const common::Rigid3d laser_from_camera(
      Eigen::Vector3d(0.05, -0.01, 0.1),
      Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5) *
          Eigen::Quaterniond(
              Eigen::AngleAxisd(0.07, Eigen::Vector3d::UnitY())));
  return laser_from_camera.inverse();
}

bool SameBits(const ThermalPoint& a, const ThermalPoint& b) {
  // ThermalPoint has no padding: 9 floats and an int32.
  static_assert(sizeof(ThermalPoint) == 40, "ThermalPoint layout");
  return std::memcmp(&a, &b, sizeof(ThermalPoint)) == 0;
}

class CompactThermalCloudTest : public ::testing::Test {
 protected:
  CompactThermalCloudTest()
      : heights_(std::make_shared<const std::vector<float>>(
            ExtrusionHeights(0.4, 3.0, ExtrusionOptions()))) {
    // A curved wall 3 to 5 m ahead.
    sensor::PointCloud scan;
    for (double y = -3.; y <= 3.; y += 0.021) {
      scan.emplace_back(4. + 0.1 * y * y, y, 0.f);
    }
    columns_ =
        ComputeWallColumns(scan, ExtrusionOptions(), ProjectionOptions());
    cv::Mat image(120, 160, CV_32FC1);
    for (int v = 0; v < 120; ++v) {
      for (int u = 0; u < 160; ++u) {
        image.at<float>(v, u) = 20.f + 0.013f * u + 0.007f * v;
      }
    }
    cloud_ = ComputeThermalCloud(columns_, *heights_, CameraFromNode(),
                                 Camera(), image, ProjectionOptions());
    cloud_.node_time = common::FromNanoseconds(123456789);
    cloud_.image_time = common::FromNanoseconds(123456790);
  }

  std::shared_ptr<const std::vector<float>> heights_;
  std::vector<WallColumn> columns_;
  ThermalCloud cloud_;
};

TEST_F(CompactThermalCloudTest, DecodesBitForBitWithoutVerbatimPoints) {
  ASSERT_GT(cloud_.points.size(), 1000u);
  const CompactThermalCloud compact = CompactThermalCloud::Create(
      cloud_, columns_, heights_, CameraFromNode(), Camera().fx());
  EXPECT_EQ(compact.num_verbatim(), 0u);
  ASSERT_EQ(compact.size(), cloud_.points.size());
  EXPECT_LT(compact.MemoryBytes(), cloud_.points.size() * 8);
  const ThermalCloud decoded = compact.Decode();
  EXPECT_EQ(decoded.node_time, cloud_.node_time);
  EXPECT_EQ(decoded.image_time, cloud_.image_time);
  EXPECT_EQ(decoded.camera_position, cloud_.camera_position);
  ASSERT_EQ(decoded.points.size(), cloud_.points.size());
  for (size_t i = 0; i < cloud_.points.size(); ++i) {
    ASSERT_TRUE(SameBits(decoded.points[i], cloud_.points[i])) << "point " << i;
    EXPECT_EQ(compact.position(i), cloud_.points[i].position);
    EXPECT_EQ(compact.normal(i), cloud_.points[i].normal);
    EXPECT_EQ(compact.temperature(i), cloud_.points[i].temperature);
  }
  const ThermalCloud for_matching = compact.DecodeForMatching();
  ASSERT_EQ(for_matching.points.size(), cloud_.points.size());
  for (size_t i = 0; i < cloud_.points.size(); ++i) {
    const ThermalPoint& a = for_matching.points[i];
    const ThermalPoint& b = cloud_.points[i];
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.temperature, b.temperature);
    EXPECT_EQ(a.column, b.column);
    EXPECT_EQ(a.range, 0.f);
  }
}

TEST_F(CompactThermalCloudTest, KeepsPointsThatDoNotRecomputeVerbatim) {
  // Points the view does not explain: a changed range, a height that is not
  // in the table and a column index outside the columns.
  ThermalCloud cloud = cloud_;
  cloud.points[3].range += 0.25f;
  cloud.points[10].position.z() = 0.123f;
  cloud.points.back().column = static_cast<int32_t>(columns_.size()) + 5;
  const CompactThermalCloud compact = CompactThermalCloud::Create(
      cloud, columns_, heights_, CameraFromNode(), Camera().fx());
  EXPECT_EQ(compact.num_verbatim(), 3u);
  const ThermalCloud decoded = compact.Decode();
  ASSERT_EQ(decoded.points.size(), cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    ASSERT_TRUE(SameBits(decoded.points[i], cloud.points[i])) << "point " << i;
  }
  EXPECT_EQ(compact.position(10), cloud.points[10].position);
  EXPECT_EQ(compact.normal(cloud.points.size() - 1),
            cloud.points.back().normal);
}

TEST_F(CompactThermalCloudTest, EmptyCloud) {
  ThermalCloud empty;
  empty.camera_position = Eigen::Vector3f(1.f, 2.f, 3.f);
  const CompactThermalCloud compact = CompactThermalCloud::Create(
      empty, columns_, heights_, CameraFromNode(), Camera().fx());
  EXPECT_TRUE(compact.empty());
  const ThermalCloud decoded = compact.Decode();
  EXPECT_TRUE(decoded.points.empty());
  EXPECT_EQ(decoded.camera_position, empty.camera_position);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
