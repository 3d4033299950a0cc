#include "thermal_slam/calibration/calibration_costs.h"

#include <cmath>
#include <memory>
#include <vector>

#include "common/math.h"
#include "gtest/gtest.h"
#include "thermal_slam/calibration/calibration_level.h"
#include "thermal_slam/calibration/calibration_problem.h"
#include "thermal_slam/calibration/synthetic_scene_for_testing.h"
#include "thermal_slam/calibration/wall_visibility.h"

namespace thermal_slam {
namespace calibration {
namespace {

// The synthetic room's images, seen with the true extrinsic and time
// offset: the views, the wall points and the edges at the walls' feet.
class ConsistencyOnSyntheticData : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::SyntheticSceneOptions scene;
    truth_.rotation = {common::DegToRad(1.5), common::DegToRad(-1.),
                       common::DegToRad(2.)};
    truth_.translation = {0.04, -0.03, 0.05};
    truth_.time_offset = {-0.03};
    scene.true_correction = truth_;
    data_ = testing::MakeSyntheticData(scene);
    stated_ = std::make_unique<StatedCamera>(data_.stated_laser_from_camera);
    context_ = CalibrationContext{&*data_.camera, stated_.get(), 0., nullptr};
    for (int i = 0; i < static_cast<int>(data_.images.size()); ++i) {
      ViewPose view;
      view.image = i;
      view.linearized_at = truth_.time_offset[0];
      view.pose = *data_.trajectory.At(
          data_.images[i].stamp + common::FromSeconds(truth_.time_offset[0]));
      view.laser_height = data_.trajectory.laser_height();
      views_.push_back(view);
    }
    VisibilityOptions options;
    options.edge_reach = 0.1;
    const WallVisibility visibility = ComputeWallVisibility(
        data_, views_,
        CorrectedLaserFromCamera(data_.stated_laser_from_camera, truth_),
        truth_.time_offset[0], options);
    images_ = BuildPyramids(data_, views_, 1);
    PointSelection selection;
    selection.max_points = 3000;
    selection.max_views_per_point = 12;
    points_ = SelectPoints(visibility, context_, views_, truth_, selection);
    EdgeSearchOptions search;
    search.window = 4.;
    search.min_contrast = 1.;
    edges_ = FindWallEdges(visibility, data_.walls, context_, views_, images_,
                           truth_, /*world_blur=*/0., search,
                           /*max_edges_per_view=*/20);
  }

  CalibrationProblemInputs Inputs() const {
    CalibrationProblemInputs inputs;
    inputs.context = &context_;
    inputs.views = &views_;
    inputs.images = &images_;
    inputs.points = &points_;
    inputs.edges = &edges_;
    inputs.consistency_sigma = 0.1;
    return inputs;
  }

  double RmsEdgeResidual(const CameraCorrection& correction) const {
    const std::vector<double> residuals = EdgeResiduals(Inputs(), correction);
    double sum = 0.;
    for (const double r : residuals) sum += r * r;
    return std::sqrt(sum / residuals.size());
  }

  CameraCorrection truth_;
  CalibrationData data_;
  std::unique_ptr<StatedCamera> stated_;
  CalibrationContext context_;
  std::vector<ViewPose> views_;
  std::vector<std::unique_ptr<ImagePyramid>> images_;
  std::vector<ObservedPoint> points_;
  std::vector<ObservedEdge> edges_;
};

TEST_F(ConsistencyOnSyntheticData, CostIsLowestAtTheTrueExtrinsic) {
  ASSERT_GT(points_.size(), 1000u);
  const double at_truth = ConsistencyScore(Inputs(), truth_);
  // The accuracy issue 27 asks for: 0.3 degrees, 2 cm, 5 ms.
  const double steps[kNumParameters] = {common::DegToRad(0.3),
                                        common::DegToRad(0.3),
                                        common::DegToRad(0.3),
                                        0.02,
                                        0.02,
                                        0.02,
                                        0.005};
  for (int i = 0; i < kNumParameters; ++i) {
    if (i == kTranslationZ) continue;
    for (const double sign : {-1., 1.}) {
      CameraCorrection moved = truth_;
      ParameterValue(i, &moved) += sign * steps[i];
      EXPECT_GT(ConsistencyScore(Inputs(), moved), 1.05 * at_truth)
          << ParameterName(i) << " " << sign * steps[i];
    }
  }
}

TEST_F(ConsistencyOnSyntheticData, OnlyTheEdgesSeeTheCameraHeight) {
  ASSERT_GT(edges_.size(), 200u);
  // The room has a ceiling in view: the heads are used, not the feet.
  for (const ObservedEdge& edge : edges_) {
    ASSERT_DOUBLE_EQ(edge.corner.z(), data_.walls.ceiling_height);
  }
  const double consistency = ConsistencyScore(Inputs(), truth_);
  const double edges = RmsEdgeResidual(truth_);
  EXPECT_LT(edges, 0.5);  // pixels
  for (const double dz : {-0.02, 0.02}) {
    CameraCorrection moved = truth_;
    moved.translation[2] += dz;
    // Vertical walls look the same from a camera moved up or down.
    EXPECT_NEAR(ConsistencyScore(Inputs(), moved), consistency,
                0.05 * consistency);
    EXPECT_GT(RmsEdgeResidual(moved), 1.5 * edges) << dz;
  }
}

}  // namespace
}  // namespace calibration
}  // namespace thermal_slam
