#include "thermal_slam/thermal/thermal_state.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "thermal_slam/thermal/thermal_state_packing.h"

namespace thermal_slam {
namespace thermal {
namespace {

absl::Status CheckLength(const std::string& what, const char* column,
                         int64_t length, int64_t expected) {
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

// Delta orders of the float columns (proto/state.proto, ThermalCloudState):
// part of the file format, chosen on site_floor (the range and the incidence
// change smoothly up a column, the footprint linearly with depth).
constexpr int kRunDeltaOrder = 0;
constexpr int kZValuesDeltaOrder = 0;
constexpr int kTemperatureDeltaOrder = 0;
constexpr int kRangeDeltaOrder = 2;
constexpr int kIncidenceDeltaOrder = 2;
constexpr int kFootprintDeltaOrder = 1;

uint32_t FloatBits(const float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

// Consecutive points of one run share column, x, y and normal, bit for bit.
bool SameRun(const ThermalPoint& a, const ThermalPoint& b) {
  return a.column == b.column &&
         FloatBits(a.position.x()) == FloatBits(b.position.x()) &&
         FloatBits(a.position.y()) == FloatBits(b.position.y()) &&
         FloatBits(a.normal.x()) == FloatBits(b.normal.x()) &&
         FloatBits(a.normal.y()) == FloatBits(b.normal.y());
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
  const size_t n = cloud.points.size();
  result.set_num_points(static_cast<uint32_t>(n));
  std::vector<float> run_x, run_y, run_normal_x, run_normal_y;
  std::vector<float> z_values;
  std::vector<float> temperature, range, incidence, footprint;
  temperature.reserve(n);
  range.reserve(n);
  incidence.reserve(n);
  footprint.reserve(n);
  result.mutable_z_index()->Reserve(static_cast<int>(n));
  int32_t previous_column = 0;
  for (size_t i = 0; i < n; ++i) {
    const ThermalPoint& point = cloud.points[i];
    if (i == 0 || !SameRun(cloud.points[i - 1], point)) {
      result.add_run_column_delta(point.column - previous_column);
      result.add_run_length(1);
      previous_column = point.column;
      run_x.push_back(point.position.x());
      run_y.push_back(point.position.y());
      run_normal_x.push_back(point.normal.x());
      run_normal_y.push_back(point.normal.y());
    } else {
      const int last = result.run_length_size() - 1;
      result.set_run_length(last, result.run_length(last) + 1);
    }
    const uint32_t z_bits = FloatBits(point.position.z());
    size_t z = 0;
    while (z < z_values.size() && FloatBits(z_values[z]) != z_bits) ++z;
    if (z == z_values.size()) z_values.push_back(point.position.z());
    result.add_z_index(static_cast<uint32_t>(z));
    temperature.push_back(point.temperature);
    range.push_back(point.range);
    incidence.push_back(point.incidence);
    footprint.push_back(point.footprint);
  }
  result.set_run_x(PackFloatColumn(run_x, kRunDeltaOrder));
  result.set_run_y(PackFloatColumn(run_y, kRunDeltaOrder));
  result.set_run_normal_x(PackFloatColumn(run_normal_x, kRunDeltaOrder));
  result.set_run_normal_y(PackFloatColumn(run_normal_y, kRunDeltaOrder));
  result.set_z_values(PackFloatColumn(z_values, kZValuesDeltaOrder));
  result.set_temperature(PackFloatColumn(temperature, kTemperatureDeltaOrder));
  result.set_range(PackFloatColumn(range, kRangeDeltaOrder));
  result.set_incidence(PackFloatColumn(incidence, kIncidenceDeltaOrder));
  result.set_footprint(PackFloatColumn(footprint, kFootprintDeltaOrder));
  return result;
}

absl::Status CheckThermalCloudColumns(const proto::ThermalCloudState& proto) {
  const std::string what = CloudName(proto);
  const uint64_t n = proto.num_points();
  const int runs = proto.run_length_size();
  if (absl::Status status = CheckLength(what, "run_column_delta",
                                        proto.run_column_delta_size(), runs);
      !status.ok()) {
    return status;
  }
  uint64_t run_points = 0;
  for (int r = 0; r < runs; ++r) {
    if (proto.run_length(r) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": run ", r, " has length 0"));
    }
    run_points += proto.run_length(r);
  }
  if (run_points != n) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, ": the runs hold ", run_points, " points, num_points says ", n));
  }
  const uint64_t bytes_per_run = 4 * static_cast<uint64_t>(runs);
  const uint64_t bytes_per_point = 4 * n;
  struct Packed {
    const char* column;
    size_t bytes;
    uint64_t expected;
    const char* per;
  };
  for (const Packed& packed :
       {Packed{"run_x", proto.run_x().size(), bytes_per_run, "run"},
        Packed{"run_y", proto.run_y().size(), bytes_per_run, "run"},
        Packed{"run_normal_x", proto.run_normal_x().size(), bytes_per_run,
               "run"},
        Packed{"run_normal_y", proto.run_normal_y().size(), bytes_per_run,
               "run"},
        Packed{"temperature", proto.temperature().size(), bytes_per_point,
               "point"},
        Packed{"range", proto.range().size(), bytes_per_point, "point"},
        Packed{"incidence", proto.incidence().size(), bytes_per_point, "point"},
        Packed{"footprint", proto.footprint().size(), bytes_per_point,
               "point"}}) {
    if (packed.bytes != packed.expected) {
      return absl::InvalidArgumentError(absl::StrCat(
          what, ": column ", packed.column, " has ", packed.bytes,
          " bytes, expected ", packed.expected, " (4 per ", packed.per, ")"));
    }
  }
  if (proto.z_values().size() % 4 != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": column z_values has ", proto.z_values().size(),
                     " bytes, not a multiple of 4"));
  }
  return CheckLength(what, "z_index", proto.z_index_size(),
                     static_cast<int64_t>(n));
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
  const size_t n = proto.num_points();
  const size_t runs = proto.run_length_size();
  const size_t num_z = proto.z_values().size() / 4;
  std::vector<float> columns[9];
  const struct {
    const std::string* bytes;
    size_t size;
    int delta_order;
    const char* name;
  } packed[9] = {
      {&proto.run_x(), runs, kRunDeltaOrder, "run_x"},
      {&proto.run_y(), runs, kRunDeltaOrder, "run_y"},
      {&proto.run_normal_x(), runs, kRunDeltaOrder, "run_normal_x"},
      {&proto.run_normal_y(), runs, kRunDeltaOrder, "run_normal_y"},
      {&proto.z_values(), num_z, kZValuesDeltaOrder, "z_values"},
      {&proto.temperature(), n, kTemperatureDeltaOrder, "temperature"},
      {&proto.range(), n, kRangeDeltaOrder, "range"},
      {&proto.incidence(), n, kIncidenceDeltaOrder, "incidence"},
      {&proto.footprint(), n, kFootprintDeltaOrder, "footprint"}};
  for (int c = 0; c < 9; ++c) {
    absl::StatusOr<std::vector<float>> values =
        UnpackFloatColumn(*packed[c].bytes, packed[c].size,
                          packed[c].delta_order, what, packed[c].name);
    if (!values.ok()) return values.status();
    columns[c] = std::move(*values);
  }
  const std::vector<float>& z_values = columns[4];
  cloud.points.resize(n);
  size_t i = 0;
  int64_t column = 0;
  for (size_t r = 0; r < runs; ++r) {
    column += proto.run_column_delta(r);
    if (column < std::numeric_limits<int32_t>::min() ||
        column > std::numeric_limits<int32_t>::max()) {
      return absl::InvalidArgumentError(absl::StrCat(
          what, ": run ", r, ": column index ", column, " is out of range"));
    }
    for (uint32_t k = 0; k < proto.run_length(r); ++k, ++i) {
      ThermalPoint& point = cloud.points[i];
      const uint32_t z = proto.z_index(i);
      if (z >= z_values.size()) {
        return absl::InvalidArgumentError(
            absl::StrCat(what, ": point ", i, ": z_index ", z,
                         " is not below the ", z_values.size(), " z_values"));
      }
      point.position =
          Eigen::Vector3f(columns[0][r], columns[1][r], z_values[z]);
      point.normal = Eigen::Vector2f(columns[2][r], columns[3][r]);
      point.temperature = columns[5][i];
      point.range = columns[6][i];
      point.incidence = columns[7][i];
      point.footprint = columns[8][i];
      point.column = static_cast<int32_t>(column);
      if (!point.position.allFinite() || !point.normal.allFinite() ||
          !std::isfinite(point.temperature) || !std::isfinite(point.range) ||
          !std::isfinite(point.incidence) || !std::isfinite(point.footprint)) {
        return absl::InvalidArgumentError(
            absl::StrCat(what, ": point ", i, " has a non-finite value"));
      }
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
