#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_COSTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_COSTS_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "ceres/autodiff_cost_function.h"
#include "thermal_slam/calibration/camera_correction.h"
#include "thermal_slam/calibration/image_pyramid.h"
#include "thermal_slam/calibration/view_projection.h"
#include "thermal_slam/thermal/camera_projector.h"

namespace thermal_slam {
namespace calibration {

// What every residual of one calibration problem shares: the camera model,
// the stated extrinsic and time offset. Must outlive the costs.
struct CalibrationContext {
  const thermal::CameraProjector* camera = nullptr;
  const StatedCamera* stated = nullptr;
  double stated_time_offset = 0.;
  // The segments' corrections, the parameter blocks of the solver (null:
  // all zero).
  const std::vector<SegmentCorrection>* segments = nullptr;

  // The correction of 'view''s segment.
  const double* SegmentOf(const ViewPose& view) const {
    static constexpr SegmentCorrection kZero{};
    return segments == nullptr ? kZero.data()
                               : (*segments)[view.segment].data();
  }
};

// Points closer to the camera's plane than this (m) cannot be projected.
inline constexpr double kMinProjectionDepth = 0.05;

// Cross-view thermal consistency, one view of one wall point:
//   r = (I_view(pi(point)) - T_point) / sigma
// with pi the projection of the map point into the view's image with the
// correction's extrinsic and time offset (MapPointInCamera), I the image
// (bicubic) at the blur 'blend' and T_point the point's temperature, a
// parameter of its own that
// the solver eliminates (Schur): summed over the views, the residuals measure
// how much the views of one wall point disagree. Parameter blocks: the
// correction's rotation (3), translation (3) and time offset (1), the
// view's segment correction (3), the point's temperature (1). The pointers
// must outlive the cost.
class ConsistencyCost {
 public:
  ConsistencyCost(const CalibrationContext* context, const ViewPose* view,
                  const ImagePyramid* image, const ImagePyramid::Blend& blend,
                  const Eigen::Vector3d& point, double inverse_sigma)
      : context_(context),
        view_(view),
        image_(image),
        blend_(blend),
        point_(point),
        inverse_sigma_(inverse_sigma) {}

  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* time_offset,
                  const T* segment, const T* temperature, T* residual) const {
    const Eigen::Matrix<T, 3, 1> p = MapPointInCamera(
        *view_, *context_->stated, context_->stated_time_offset, rotation,
        translation, time_offset, segment, point_);
    if (!(p.z() > T(kMinProjectionDepth))) return false;
    const Eigen::Matrix<T, 2, 1> pixel = context_->camera->ProjectUnchecked(p);
    residual[0] =
        (image_->Sample(pixel.x(), pixel.y(), blend_) - temperature[0]) *
        inverse_sigma_;
    return true;
  }

  static ceres::CostFunction* Create(const CalibrationContext* context,
                                     const ViewPose* view,
                                     const ImagePyramid* image,
                                     const ImagePyramid::Blend& blend,
                                     const Eigen::Vector3d& point,
                                     double inverse_sigma) {
    return new ceres::AutoDiffCostFunction<ConsistencyCost, 1, 3, 3, 1,
                                           kSegmentSize, 1>(
        new ConsistencyCost(context, view, image, blend, point, inverse_sigma));
  }

 private:
  const CalibrationContext* context_;
  const ViewPose* view_;
  const ImagePyramid* image_;
  const ImagePyramid::Blend blend_;
  const Eigen::Vector3d point_;
  const double inverse_sigma_;
};

// A laser wall's foot (or head) against the thermal edge found in the image:
//   r = ((pi(corner) - edge_point) . edge_normal) / sigma
// the distance (pixels) of the edge point found in the image from the line
// the projected wall-floor (wall-ceiling) line makes, linearised at the
// projected corner. Parameter blocks: the correction's rotation (3),
// translation (3) and time offset (1), the view's segment correction (3).
class EdgeCost {
 public:
  EdgeCost(const CalibrationContext* context, const ViewPose* view,
           const Eigen::Vector3d& corner, const Eigen::Vector2d& edge_point,
           const Eigen::Vector2d& edge_normal, double inverse_sigma)
      : context_(context),
        view_(view),
        corner_(corner),
        edge_point_(edge_point),
        edge_normal_(edge_normal),
        inverse_sigma_(inverse_sigma) {}

  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* time_offset,
                  const T* segment, T* residual) const {
    const Eigen::Matrix<T, 3, 1> p = MapPointInCamera(
        *view_, *context_->stated, context_->stated_time_offset, rotation,
        translation, time_offset, segment, corner_);
    if (!(p.z() > T(kMinProjectionDepth))) return false;
    const Eigen::Matrix<T, 2, 1> pixel = context_->camera->ProjectUnchecked(p);
    residual[0] = ((pixel.x() - edge_point_.x()) * edge_normal_.x() +
                   (pixel.y() - edge_point_.y()) * edge_normal_.y()) *
                  inverse_sigma_;
    return true;
  }

  static ceres::CostFunction* Create(const CalibrationContext* context,
                                     const ViewPose* view,
                                     const Eigen::Vector3d& corner,
                                     const Eigen::Vector2d& edge_point,
                                     const Eigen::Vector2d& edge_normal,
                                     double inverse_sigma) {
    return new ceres::AutoDiffCostFunction<EdgeCost, 1, 3, 3, 1, kSegmentSize>(
        new EdgeCost(context, view, corner, edge_point, edge_normal,
                     inverse_sigma));
  }

 private:
  const CalibrationContext* context_;
  const ViewPose* view_;
  const Eigen::Vector3d corner_;
  const Eigen::Vector2d edge_point_;
  const Eigen::Vector2d edge_normal_;
  const double inverse_sigma_;
};

// The pixel of map point 'point' in 'view' with 'correction', or nullopt if
// it lies closer than kMinProjectionDepth to the camera's plane.
std::optional<Eigen::Vector2d> ProjectMapPoint(
    const CalibrationContext& context, const ViewPose& view,
    const CameraCorrection& correction, const Eigen::Vector3d& point);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_COSTS_H_
