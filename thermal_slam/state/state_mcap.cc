#include "thermal_slam/state/state_mcap.h"

#include <cstring>

#include "absl/strings/str_cat.h"
#include "io/ros2_bag_writer.h"
#include "thermal_slam/state/state_outputs.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {
namespace {

constexpr char kFrame[] = "map";

std_msgs::Header MapHeader(common::Time time) {
  std_msgs::Header header;
  uint32_t sec, nsec;
  common::ToRos(time, &sec, &nsec);
  header.stamp = ros::Time(sec, nsec);
  header.frame_id = kFrame;
  return header;
}

// map_server's reading of a map.pgm grey value (negate 0): occupied above
// 0.65, free below 0.196, unknown between.
int8_t Occupancy(uint8_t grey) {
  const double occupied = (255. - grey) / 255.;
  if (occupied > 0.65) return 100;
  if (occupied < 0.196) return 0;
  return -1;
}

nav_msgs::OccupancyGrid ToOccupancyGrid(const OccupancyImage& map,
                                        common::Time time) {
  nav_msgs::OccupancyGrid grid;
  grid.header = MapHeader(time);
  grid.info.map_load_time = grid.header.stamp;
  grid.info.resolution = static_cast<float>(map.resolution);
  grid.info.width = static_cast<uint32_t>(map.pixels.cols);
  grid.info.height = static_cast<uint32_t>(map.pixels.rows);
  grid.info.origin.position.x = map.origin.x();
  grid.info.origin.position.y = map.origin.y();
  grid.info.origin.orientation.w = 1.;
  grid.data.reserve(static_cast<size_t>(map.pixels.cols) * map.pixels.rows);
  // The grid's first row is at the origin, the image's at the top.
  for (int row = map.pixels.rows - 1; row >= 0; --row) {
    const uint8_t* pixels = map.pixels.ptr<uint8_t>(row);
    for (int column = 0; column < map.pixels.cols; ++column) {
      grid.data.push_back(Occupancy(pixels[column]));
    }
  }
  return grid;
}

sensor_msgs::PointCloud2 ToPointCloud(
    const std::vector<thermal::ThermalMapPoint>& points, common::Time time) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header = MapHeader(time);
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(points.size());
  const char* names[] = {"x", "y", "z", "temperature"};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::PointField field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.is_bigendian = 0;
  cloud.point_step = 16;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<size_t>(cloud.row_step));
  for (size_t i = 0; i < points.size(); ++i) {
    const float values[4] = {points[i].position.x(), points[i].position.y(),
                             points[i].position.z(), points[i].temperature};
    std::memcpy(cloud.data.data() + 16 * i, values, sizeof(values));
  }
  cloud.is_dense = 1;
  return cloud;
}

}  // namespace

absl::Status WriteStateMcap(const SavedState& state, const std::string& path) {
  const absl::StatusOr<std::vector<io::TimedPose>> poses =
      NewestScanPosesInMap(state);
  if (!poses.ok()) return poses.status();
  absl::StatusOr<OccupancyImage> map =
      RenderNodesOccupancy(state.nodes, state.options);
  if (!map.ok()) return map.status();
  std::vector<thermal::ThermalMapPoint> thermal_points;
  const bool thermal = state.options.thermal().enabled();
  if (thermal) {
    absl::StatusOr<std::vector<thermal::ThermalMapPoint>> points =
        thermal::ThermalMapFromProto(state.thermal_map);
    if (!points.ok()) return points.status();
    thermal_points = std::move(*points);
  }

  absl::StatusOr<std::unique_ptr<io::Ros2BagWriter>> writer =
      io::Ros2BagWriter::Open(path, io::Ros2BagWriter::Format::kMcap);
  if (!writer.ok()) return writer.status();
  for (const io::TimedPose& pose : *poses) {
    geometry_msgs::PoseStamped message;
    message.header = MapHeader(pose.time);
    const Eigen::Vector3d& t = pose.pose.translation();
    const Eigen::Quaterniond& q = pose.pose.rotation();
    message.pose.position.x = t.x();
    message.pose.position.y = t.y();
    message.pose.position.z = t.z();
    message.pose.orientation.x = q.x();
    message.pose.orientation.y = q.y();
    message.pose.orientation.z = q.z();
    message.pose.orientation.w = q.w();
    if (absl::Status s = (*writer)->WriteMessage("/trajectory", message);
        !s.ok()) {
      return s;
    }
  }
  const common::Time end = poses->back().time;
  if (absl::Status s =
          (*writer)->WriteMessage("/map", ToOccupancyGrid(*map, end));
      !s.ok()) {
    return s;
  }
  if (thermal) {
    if (absl::Status s = (*writer)->WriteMessage(
            "/thermal_map", ToPointCloud(thermal_points, end));
        !s.ok()) {
      return s;
    }
  }
  return (*writer)->Close();
}

}  // namespace state
}  // namespace thermal_slam
