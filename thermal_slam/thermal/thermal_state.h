#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_H_

// Conversions of thermal clouds and the fused thermal map to the column
// records of a state file (proto/state.proto) and back. Exact: floats stay
// floats, stamps are nanoseconds. The readers check that every column has one
// entry per point and that values are finite.

#include <vector>

#include "absl/status/statusor.h"
#include "mapping/id.h"
#include "proto/state.pb.h"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {

proto::ThermalCloudState ThermalCloudToProto(const mapping::NodeId& node_id,
                                             const ThermalCloud& cloud);
struct ThermalCloudFromState {
  mapping::NodeId node_id;
  ThermalCloud cloud;
};
absl::StatusOr<ThermalCloudFromState> ThermalCloudFromProto(
    const proto::ThermalCloudState& proto);

proto::ThermalMapState ThermalMapToProto(
    const std::vector<ThermalMapPoint>& points);
absl::StatusOr<std::vector<ThermalMapPoint>> ThermalMapFromProto(
    const proto::ThermalMapState& proto);

// OK if the packed columns have the lengths a thermal cloud / map of their
// number of points needs; else InvalidArgument naming the column, its length
// and the expected length.
absl::Status CheckThermalCloudColumns(const proto::ThermalCloudState& proto);
absl::Status CheckThermalMapColumns(const proto::ThermalMapState& proto);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_H_
