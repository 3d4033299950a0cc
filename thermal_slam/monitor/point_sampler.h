#ifndef THERMAL_SLAM_THERMAL_SLAM_MONITOR_POINT_SAMPLER_H_
#define THERMAL_SLAM_THERMAL_SLAM_MONITOR_POINT_SAMPLER_H_

#include <memory>
#include <optional>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "proto/monitor_options.pb.h"
#include "thermal_slam/monitor/surface_points.h"

namespace thermal_slam {
namespace monitor {

struct PointSample {
  float temperature;         // degC
  float standard_deviation;  // degC
  int32_t num_views;         // largest view count of the map points used
  int32_t num_points;        // map points used
};

absl::Status ValidateSamplingOptions(
    const proto::MonitorSamplingOptions& options);

// A session's temperature at fixed points: the session's thermal map points
// (site frame) within options.radius of the point, normal compatible, with
// enough views and a small enough spread, averaged with weights
// w = num_views / (1 + (std / reference_std)^2). The reported standard
// deviation combines the points' own spread and their scatter about the mean:
// sqrt(sum w (std_i^2 + (T_i - T)^2) / sum w). A 3D k-d tree (nanoflann).
class PointSampler {
 public:
  PointSampler(std::vector<SurfacePoint> points,
               const proto::MonitorSamplingOptions& options);
  ~PointSampler();
  PointSampler(const PointSampler&) = delete;
  PointSampler& operator=(const PointSampler&) = delete;

  // Nothing when fewer than options.min_points usable map points are near.
  std::optional<PointSample> Sample(const Eigen::Vector3d& position,
                                    const Eigen::Vector2d& normal) const;

 private:
  struct Tree;
  const std::vector<SurfacePoint> points_;
  const proto::MonitorSamplingOptions options_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace monitor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_MONITOR_POINT_SAMPLER_H_
