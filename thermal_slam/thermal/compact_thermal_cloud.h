#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_COMPACT_THERMAL_CLOUD_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_COMPACT_THERMAL_CLOUD_H_

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace thermal {

// A thermal cloud as the thermal plugin keeps it in memory for the whole run:
// 7 bytes per point (its wall column, its height and its temperature) instead
// of sizeof(ThermalPoint) = 40. Position and normal come from the column and
// height tables; range, incidence and footprint are recomputed from the view
// (camera_from_node, fx) with the arithmetic of ComputeThermalCloud
// (WallPointInCamera, CosIncidence, ...). Lossless: Create() checks every
// point and keeps the few that do not recompute to the same bits (or do not
// fit the tables) verbatim, so Decode() returns the original cloud bit for
// bit.
class CompactThermalCloud {
 public:
  // 'cloud' as ComputeThermalCloud returned it for 'columns' and '*heights'
  // with a camera at 'camera_from_node' of focal length 'fx'.
  static CompactThermalCloud Create(
      const ThermalCloud& cloud, const std::vector<WallColumn>& columns,
      std::shared_ptr<const std::vector<float>> heights,
      const common::Rigid3d& camera_from_node, double fx);

  size_t size() const { return temperature_.size(); }
  bool empty() const { return temperature_.empty(); }
  common::Time node_time() const { return node_time_; }

  // What the thermal residuals need of point i, without decoding the cloud.
  Eigen::Vector3f position(size_t i) const;
  Eigen::Vector2f normal(size_t i) const;
  float temperature(size_t i) const { return temperature_[i]; }
  // Camera centre at the image stamp, in the node frame.
  const Eigen::Vector3f& camera_position() const { return camera_position_; }

  // The original cloud.
  ThermalCloud Decode() const;
  // The cloud with only what matching needs (position, normal, temperature,
  // column; range, incidence and footprint 0 except for verbatim points):
  // Decode() without the per-point square root and arc cosine.
  ThermalCloud DecodeForMatching() const;

  // Heap bytes held (the shared height table not counted).
  size_t MemoryBytes() const;
  // Points kept verbatim (they did not recompute exactly).
  size_t num_verbatim() const { return verbatim_.size(); }

 private:
  struct Column {
    int32_t index;  // ThermalPoint::column
    WallColumn column;
  };
  static constexpr uint16_t kVerbatim = 0xffff;

  // Point i from its column, height and temperature; range, incidence and
  // footprint only with 'view_attributes' (0 otherwise).
  ThermalPoint Recompute(size_t i, bool view_attributes) const;
  ThermalCloud DecodeWith(bool view_attributes) const;

  common::Time node_time_;
  common::Time image_time_;
  Eigen::Vector3f camera_position_ = Eigen::Vector3f::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  double fx_ = 1.;
  std::shared_ptr<const std::vector<float>> heights_;
  std::vector<Column> columns_;  // the columns the points use
  // Per point: index into columns_ (kVerbatim: see verbatim_), into heights_,
  // and the temperature.
  std::vector<uint16_t> column_slot_;
  std::vector<uint8_t> height_index_;
  std::vector<float> temperature_;
  // (point index, point), ascending index.
  std::vector<std::pair<uint32_t, ThermalPoint>> verbatim_;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_COMPACT_THERMAL_CLOUD_H_
