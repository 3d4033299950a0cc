#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"

namespace thermal_slam {
namespace thermal {

// A wall point the camera saw: its position (a trajectory's local frame, m)
// and temperature (degC).
struct TexturePoint {
  Eigen::Vector3f position;
  float temperature;
};

// The walls' temperature texture as the camera has seen it so far, in one
// trajectory's local frame: the mean temperature per cubic voxel. Thermal
// odometry (thermal_odometry.h) registers each new frame against it. The
// oldest half of the voxels is forgotten whenever more than 'max_voxels'
// hold a value, so memory stays bounded on long runs.
class WallTextureMap {
 public:
  // 'voxel_size' (m) > 0, 'max_voxels' > 0.
  WallTextureMap(double voxel_size, int64_t max_voxels);

  // Adds the points of one frame, seen at 'time_s' (any clock, increasing).
  void Insert(const std::vector<TexturePoint>& points, double time_s);
  // Forgets the voxels last seen before 'time_s'.
  void ForgetSeenBefore(double time_s);

  // The temperature at 'position': the means of the 2 x 2 voxels around it
  // in the horizontal plane (its own layer), bilinearly weighted and
  // renormalised over those that hold a value (a wall one voxel thick still
  // interpolates along itself). nullopt when those hold less than a quarter
  // of the weight.
  std::optional<float> Lookup(const Eigen::Vector3f& position) const;
  // Lookup's value and its gradient in the horizontal plane (degC/m): the
  // derivative of the renormalised bilinear interpolation, exact inside the
  // 2 x 2 voxels around 'position' (it jumps where their set changes).
  struct ValueAndGradient {
    float value = 0.f;
    Eigen::Vector2f gradient = Eigen::Vector2f::Zero();
  };
  std::optional<ValueAndGradient> LookupWithGradient(
      const Eigen::Vector3f& position) const;
  // Lookup at 'position' + each of 'offsets', in order: the same values, but
  // each voxel is searched once for all nearby offsets (thermal odometry's
  // search window).
  void LookupAtOffsets(const Eigen::Vector3f& position,
                       const std::vector<Eigen::Vector3f>& offsets,
                       std::vector<std::optional<float>>* values) const;

  int64_t num_voxels() const { return static_cast<int64_t>(voxels_.size()); }
  double voxel_size() const { return voxel_size_; }

 private:
  struct Voxel {
    float temperature_sum = 0.f;
    float count = 0.f;
    double last_seen_s = 0.;
  };
  static uint64_t Key(int64_t x, int64_t y, int64_t z);
  const Voxel* Find(uint64_t key) const;  // nullptr if empty
  // Lookup's interpolation, with 'find_voxel(key)' for Find; the gradient
  // only if kWithGradient.
  template <bool kWithGradient, typename FindVoxel>
  std::optional<ValueAndGradient> Interpolate(const Eigen::Vector3f& position,
                                              FindVoxel&& find_voxel) const;
  // Forgets the voxels seen longest ago, half of them.
  void ForgetOldest();

  const double voxel_size_;
  const int64_t max_voxels_;
  absl::flat_hash_map<uint64_t, Voxel> voxels_;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_H_
