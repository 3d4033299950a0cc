#include "thermal_slam/thermal/thermal_state.h"

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace thermal {
namespace {

absl::Status CheckLength(const std::string& what, const char* column,
                         int length, int expected) {
  if (length == expected) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(what, ": column ", column, " has ", length,
                   " values, expected ", expected));
}

std::string CloudName(const proto::ThermalCloudState& proto) {
  return absl::StrCat("thermal cloud of node (",
                      proto.node_id().trajectory_id(), ", ",
                      proto.node_id().node_index(), ")");
}

}  // namespace

proto::ThermalCloudState ThermalCloudToProto(const mapping::NodeId& node_id,
                                             const ThermalCloud& cloud) {
  proto::ThermalCloudState result;
  result.mutable_node_id()->set_trajectory_id(node_id.trajectory_id);
  result.mutable_node_id()->set_node_index(node_id.node_index);
  result.set_node_time_ns(common::ToNanoseconds(cloud.node_time));
  result.set_image_time_ns(common::ToNanoseconds(cloud.image_time));
  result.mutable_camera_position()->set_x(cloud.camera_position.x());
  result.mutable_camera_position()->set_y(cloud.camera_position.y());
  result.mutable_camera_position()->set_z(cloud.camera_position.z());
  const int n = static_cast<int>(cloud.points.size());
  result.mutable_xyz()->Reserve(3 * n);
  result.mutable_normal_xy()->Reserve(2 * n);
  for (const ThermalPoint& point : cloud.points) {
    for (int i = 0; i < 3; ++i) result.add_xyz(point.position[i]);
    for (int i = 0; i < 2; ++i) result.add_normal_xy(point.normal[i]);
    result.add_temperature(point.temperature);
    result.add_range(point.range);
    result.add_incidence(point.incidence);
    result.add_footprint(point.footprint);
    result.add_column(point.column);
  }
  return result;
}

absl::Status CheckThermalCloudColumns(const proto::ThermalCloudState& proto) {
  const std::string what = CloudName(proto);
  const int n = proto.temperature_size();
  for (const absl::Status& status :
       {CheckLength(what, "xyz", proto.xyz_size(), 3 * n),
        CheckLength(what, "normal_xy", proto.normal_xy_size(), 2 * n),
        CheckLength(what, "range", proto.range_size(), n),
        CheckLength(what, "incidence", proto.incidence_size(), n),
        CheckLength(what, "footprint", proto.footprint_size(), n),
        CheckLength(what, "column", proto.column_size(), n)}) {
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::StatusOr<ThermalCloudFromState> ThermalCloudFromProto(
    const proto::ThermalCloudState& proto) {
  if (absl::Status status = CheckThermalCloudColumns(proto); !status.ok()) {
    return status;
  }
  const std::string what = CloudName(proto);
  ThermalCloudFromState result;
  result.node_id = mapping::NodeId{proto.node_id().trajectory_id(),
                                   proto.node_id().node_index()};
  ThermalCloud& cloud = result.cloud;
  cloud.node_time = common::FromNanoseconds(proto.node_time_ns());
  cloud.image_time = common::FromNanoseconds(proto.image_time_ns());
  cloud.camera_position =
      Eigen::Vector3d(proto.camera_position().x(), proto.camera_position().y(),
                      proto.camera_position().z())
          .cast<float>();
  if (!cloud.camera_position.allFinite()) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": non-finite camera_position"));
  }
  const int n = proto.temperature_size();
  cloud.points.resize(n);
  for (int i = 0; i < n; ++i) {
    ThermalPoint& point = cloud.points[i];
    point.position = Eigen::Vector3f(proto.xyz(3 * i), proto.xyz(3 * i + 1),
                                     proto.xyz(3 * i + 2));
    point.normal =
        Eigen::Vector2f(proto.normal_xy(2 * i), proto.normal_xy(2 * i + 1));
    point.temperature = proto.temperature(i);
    point.range = proto.range(i);
    point.incidence = proto.incidence(i);
    point.footprint = proto.footprint(i);
    point.column = proto.column(i);
    if (!point.position.allFinite() || !point.normal.allFinite() ||
        !std::isfinite(point.temperature) || !std::isfinite(point.range) ||
        !std::isfinite(point.incidence) || !std::isfinite(point.footprint)) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": point ", i, " has a non-finite value"));
    }
  }
  return result;
}

proto::ThermalMapState ThermalMapToProto(
    const std::vector<ThermalMapPoint>& points) {
  proto::ThermalMapState result;
  const int n = static_cast<int>(points.size());
  result.mutable_xyz()->Reserve(3 * n);
  result.mutable_normal_xy()->Reserve(2 * n);
  for (const ThermalMapPoint& point : points) {
    for (int i = 0; i < 3; ++i) result.add_xyz(point.position[i]);
    for (int i = 0; i < 2; ++i) result.add_normal_xy(point.normal[i]);
    result.add_temperature(point.temperature);
    result.add_standard_deviation(point.standard_deviation);
    result.add_num_views(point.num_views);
    result.add_first_time_ns(common::ToNanoseconds(point.first_time));
    result.add_last_time_ns(common::ToNanoseconds(point.last_time));
    result.add_viewpoint_baseline(point.viewpoint_baseline);
  }
  return result;
}

absl::Status CheckThermalMapColumns(const proto::ThermalMapState& proto) {
  const std::string what = "thermal map";
  const int n = proto.temperature_size();
  for (const absl::Status& status :
       {CheckLength(what, "xyz", proto.xyz_size(), 3 * n),
        CheckLength(what, "normal_xy", proto.normal_xy_size(), 2 * n),
        CheckLength(what, "standard_deviation", proto.standard_deviation_size(),
                    n),
        CheckLength(what, "num_views", proto.num_views_size(), n),
        CheckLength(what, "first_time_ns", proto.first_time_ns_size(), n),
        CheckLength(what, "last_time_ns", proto.last_time_ns_size(), n),
        CheckLength(what, "viewpoint_baseline", proto.viewpoint_baseline_size(),
                    n)}) {
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<ThermalMapPoint>> ThermalMapFromProto(
    const proto::ThermalMapState& proto) {
  if (absl::Status status = CheckThermalMapColumns(proto); !status.ok()) {
    return status;
  }
  const int n = proto.temperature_size();
  std::vector<ThermalMapPoint> points(n);
  for (int i = 0; i < n; ++i) {
    ThermalMapPoint& point = points[i];
    point.position = Eigen::Vector3f(proto.xyz(3 * i), proto.xyz(3 * i + 1),
                                     proto.xyz(3 * i + 2));
    point.normal =
        Eigen::Vector2f(proto.normal_xy(2 * i), proto.normal_xy(2 * i + 1));
    point.temperature = proto.temperature(i);
    point.standard_deviation = proto.standard_deviation(i);
    point.num_views = proto.num_views(i);
    point.first_time = common::FromNanoseconds(proto.first_time_ns(i));
    point.last_time = common::FromNanoseconds(proto.last_time_ns(i));
    point.viewpoint_baseline = proto.viewpoint_baseline(i);
    if (!point.position.allFinite() || !point.normal.allFinite() ||
        !std::isfinite(point.temperature) ||
        !std::isfinite(point.standard_deviation) ||
        !std::isfinite(point.viewpoint_baseline) || point.num_views < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("thermal map: point ", i,
                       " has a non-finite value or a negative view count"));
    }
  }
  return points;
}

}  // namespace thermal
}  // namespace thermal_slam
