#include "thermal_slam/calibration/calibration_costs.h"

namespace thermal_slam {
namespace calibration {

std::optional<Eigen::Vector2d> ProjectMapPoint(
    const CalibrationContext& context, const ViewPose& view,
    const CameraCorrection& correction, const Eigen::Vector3d& point) {
  const Eigen::Vector3d p = MapPointInCamera(
      view, *context.stated, context.stated_time_offset,
      correction.rotation.data(), correction.translation.data(),
      correction.time_offset.data(), context.SegmentOf(view), point);
  if (!(p.z() > kMinProjectionDepth)) return std::nullopt;
  return context.camera->ProjectUnchecked(p);
}

}  // namespace calibration
}  // namespace thermal_slam
