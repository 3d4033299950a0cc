#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_ODOMETRY_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_ODOMETRY_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/wall_texture_map.h"

namespace thermal_slam {
namespace thermal {

// A frame's shift along a direction, registered against the wall texture.
struct AlongRegistration {
  double shift = 0.;         // m along the direction
  double shift_stddev = 0.;  // m, from the cost's curvature and residuals
  int num_points = 0;        // points the texture map had a value for
  // The variance of the temperature differences at the shift, and its mean
  // over the search window (degC^2): how much of the texture the shift
  // explains.
  double residual_variance = 0.;
  double mean_variance = 0.;
};

// One wall point's photometric residual at a shift s along a direction d:
// the temperature difference T - map(p + s d) (degC) and its derivative in
// s, -grad map(p + s d) . d (degC/m).
struct PhotometricResidual {
  double difference = 0.;
  double derivative = 0.;
};

// 'point''s residual at 'shift' (m) along 'along' (unit, horizontal);
// nullopt where the map holds no value.
std::optional<PhotometricResidual> EvaluatePhotometricResidual(
    const TexturePoint& point, const WallTextureMap& map,
    const Eigen::Vector2f& along, double shift);

// Thermal odometry (issue #26): where the laser fixes nothing along
// 'direction' (unit, horizontal), the frame's wall points ('points', placed
// with the laser's pose) are slid along it by s, and the s is kept that
// minimises the variance of T_i - map(p_i + s * direction) over the points
// the map holds a value for (the variance, not the mean square: a camera
// offset between frames does not move it). The cost is searched over
// [-search_half_width, search_half_width] in steps of the map's voxel (its
// interpolation is linear between voxel centres), widened by the half-width
// on a side, up to three times, while the best step is at that edge. A
// parabola through the best step and its neighbours starts Gauss-Newton on
// the photometric residuals, which refines s. Only points on walls along the
// direction are used ('normals', horizontal, one per point: |n . d| <= 0.5).
// shift_stddev is the larger of sqrt(sigma^2 / H), with sigma^2 the
// residuals' variance and H the Gauss-Newton information sum (J_i - mean
// J)^2, and half the difference between the shifts of the frame's two
// halves along the direction, each searched and refined alone. nullopt when
// fewer than min_points points (half as many for a half) overlap the map at
// some step, when the best step is at the widest window's edge, when the
// refinement leaves the best step's neighbourhood, or when the frame is
// thermally flat: the cost does not curve up around the best step, or the best
// shift explains less than half of the variance averaged over the window (the
// rest is the camera's noise).
std::optional<AlongRegistration> RegisterAlong(
    const std::vector<TexturePoint>& points,
    const std::vector<Eigen::Vector2f>& normals, const WallTextureMap& map,
    const Eigen::Vector2d& direction,
    const proto::ThermalOdometryOptions& options);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_ODOMETRY_H_
