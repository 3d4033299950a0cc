#include "tests/testing/ros2_interop.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "gtest/gtest.h"
#include "io/mcap_reader.h"
#include "io/ros2_messages.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace testing {
namespace {

const std::string kInterop =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/tests/interop";

using Fields = std::map<std::string, std::string>;

// Adds the fields of one decoded message under 'prefix' ("TOPIC first ").
class FieldWriter {
 public:
  FieldWriter(Fields* fields, std::string prefix)
      : fields_(fields), prefix_(std::move(prefix)) {}
  void Number(const std::string& path, double value) {
    (*fields_)[prefix_ + path] = absl::StrFormat("%.17g", value);
  }
  void Text(const std::string& path, const std::string& value) {
    (*fields_)[prefix_ + path] = value;
  }
  void Bool(const std::string& path, bool value) {
    (*fields_)[prefix_ + path] = value ? "true" : "false";
  }
  template <typename Array>
  void Numbers(const std::string& path, const Array& values) {
    Number(path + ".length", static_cast<double>(values.size()));
    for (size_t i = 0; i < values.size(); ++i) {
      Number(absl::StrCat(path, ".", i), static_cast<double>(values[i]));
    }
  }
  void Header(const std_msgs::Header& header) {
    Number("header.stamp.sec", header.stamp.sec);
    Number("header.stamp.nanosec", header.stamp.nsec);
    Text("header.frame_id", header.frame_id);
  }
  template <typename V>
  void Xyz(const std::string& path, const V& v) {
    Number(path + ".x", v.x);
    Number(path + ".y", v.y);
    Number(path + ".z", v.z);
  }
  template <typename Q>
  void Quaternion(const std::string& path, const Q& q) {
    Xyz(path, q);
    Number(path + ".w", q.w);
  }

 private:
  Fields* fields_;
  std::string prefix_;
};

template <typename T>
bool Decode(const io::McapMessage& message, T* decoded, std::string* error) {
  const absl::Status status =
      io::DecodeRos2(message.data.data(), message.data.size(), decoded);
  if (!status.ok()) *error = std::string(status.message());
  return status.ok();
}

// The fields of 'message' by its schema name; false for an unknown type.
bool AddFields(const io::McapMessage& message, FieldWriter* out,
               std::string* error) {
  const std::string& type = message.schema_name;
  if (type == "sensor_msgs/msg/LaserScan") {
    sensor_msgs::LaserScan m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Number("angle_min", m.angle_min);
    out->Number("angle_increment", m.angle_increment);
    out->Number("range_max", m.range_max);
    out->Number("time_increment", m.time_increment);
    out->Numbers("ranges", m.ranges);
  } else if (type == "sensor_msgs/msg/Imu") {
    sensor_msgs::Imu m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Xyz("linear_acceleration", m.linear_acceleration);
    out->Xyz("angular_velocity", m.angular_velocity);
    out->Quaternion("orientation", m.orientation);
    out->Numbers("orientation_covariance", m.orientation_covariance);
  } else if (type == "sensor_msgs/msg/Image") {
    sensor_msgs::Image m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Number("width", m.width);
    out->Number("height", m.height);
    out->Text("encoding", m.encoding);
    out->Number("step", m.step);
    out->Numbers("data", m.data);
  } else if (type == "sensor_msgs/msg/CameraInfo") {
    sensor_msgs::CameraInfo m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Number("width", m.width);
    out->Number("height", m.height);
    out->Text("distortion_model", m.distortion_model);
    out->Numbers("k", m.K);
    out->Numbers("d", m.D);
  } else if (type == "nav_msgs/msg/Odometry") {
    nav_msgs::Odometry m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Text("child_frame_id", m.child_frame_id);
    out->Xyz("pose.pose.position", m.pose.pose.position);
    out->Quaternion("pose.pose.orientation", m.pose.pose.orientation);
  } else if (type == "geometry_msgs/msg/PoseStamped") {
    geometry_msgs::PoseStamped m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Xyz("pose.position", m.pose.position);
    out->Quaternion("pose.orientation", m.pose.orientation);
  } else if (type == "nav_msgs/msg/OccupancyGrid") {
    nav_msgs::OccupancyGrid m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Number("info.resolution", m.info.resolution);
    out->Number("info.width", m.info.width);
    out->Number("info.height", m.info.height);
    out->Xyz("info.origin.position", m.info.origin.position);
    out->Numbers("data", m.data);
  } else if (type == "sensor_msgs/msg/PointCloud2") {
    sensor_msgs::PointCloud2 m;
    if (!Decode(message, &m, error)) return false;
    out->Header(m.header);
    out->Number("height", m.height);
    out->Number("width", m.width);
    out->Number("point_step", m.point_step);
    out->Number("row_step", m.row_step);
    out->Bool("is_dense", m.is_dense != 0);
    out->Number("fields.length", static_cast<double>(m.fields.size()));
    for (size_t i = 0; i < m.fields.size(); ++i) {
      const std::string field = absl::StrCat("fields.", i);
      out->Text(field + ".name", m.fields[i].name);
      out->Number(field + ".offset", m.fields[i].offset);
      out->Number(field + ".datatype", m.fields[i].datatype);
    }
    out->Number("data.length", static_cast<double>(m.data.size()));
  } else {
    *error = "no field list for type " + type;
    return false;
  }
  return true;
}

bool SameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  double x, y;
  if (!absl::SimpleAtod(a, &x) || !absl::SimpleAtod(b, &y)) return false;
  return x == y || (std::isnan(x) && std::isnan(y));
}

}  // namespace

const char kNodeInteropMissing[] =
    "tests/interop/node_modules is missing: run "
    "scripts/install_dependencies.sh "
    "(it installs nodejs, npm and the npm packages of "
    "tests/interop/package.json)";

bool NodeInteropInstalled() {
  std::error_code error;
  return std::filesystem::exists(
             kInterop + "/node_modules/@mcap/core/package.json", error) &&
         std::filesystem::exists(
             kInterop +
                 "/node_modules/@foxglove/rosmsg2-serialization/package.json",
             error);
}

std::string NodeScript(const std::string& script) {
  return "node '" + kInterop + "/" + script + "'";
}

McapSummary ReadWithNode(const std::string& path) {
  McapSummary summary;
  const ProgramResult result =
      RunCommand(NodeScript("read_mcap.mjs") + " '" + path + "'");
  if (result.exit_code != 0) {
    summary.error = "read_mcap.mjs failed: " + result.output;
    return summary;
  }
  for (const std::string& line :
       std::vector<std::string>(absl::StrSplit(result.output, '\n'))) {
    if (line.empty()) continue;
    const std::vector<std::string> words = absl::StrSplit(line, ' ');
    if (words[0] == "topic" && words.size() == 6) {
      summary.topics[words[1]] =
          absl::StrCat(words[2], " ", words[3], " ", words[4], " ", words[5]);
    } else if (words[0] == "field" && words.size() >= 4) {
      // The value may hold spaces.
      const size_t start = words[0].size() + words[1].size() + words[2].size() +
                           words[3].size() + 4;
      summary.fields[absl::StrCat(words[1], " ", words[2], " ", words[3])] =
          start <= line.size() ? line.substr(start) : "";
    } else {
      summary.error = "read_mcap.mjs printed an unexpected line: " + line;
      return summary;
    }
  }
  return summary;
}

McapSummary ReadWithThermalSlam(const std::string& path) {
  McapSummary summary;
  auto reader = io::McapReader::Open(path);
  if (!reader.ok()) {
    summary.error = std::string(reader.status().message());
    return summary;
  }
  struct Topic {
    std::string schema, encoding;
    int count = 0;
    io::McapMessage first, last;
  };
  std::map<std::string, Topic> topics;
  for (;;) {
    auto next = (*reader)->Next();
    if (!next.ok()) {
      summary.error = std::string(next.status().message());
      return summary;
    }
    if (!next->has_value()) break;
    Topic& topic = topics[(*next)->topic];
    if (topic.count++ == 0) {
      topic.schema = (*next)->schema_name;
      topic.encoding = (*next)->message_encoding;
      topic.first = **next;
    }
    topic.last = std::move(**next);
  }
  for (const auto& [name, topic] : topics) {
    // Every schema ThermalSLAM writes is ros2msg.
    summary.topics[name] = absl::StrCat(topic.schema, " ros2msg ",
                                        topic.encoding, " ", topic.count);
    for (const auto& [which, message] :
         {std::pair<std::string, const io::McapMessage*>{"first", &topic.first},
          {"last", &topic.last}}) {
      FieldWriter out(&summary.fields, absl::StrCat(name, " ", which, " "));
      if (!AddFields(*message, &out, &summary.error)) return summary;
    }
  }
  return summary;
}

void ExpectSameFields(const McapSummary& node, const McapSummary& ours) {
  EXPECT_FALSE(node.fields.empty());
  for (const auto& [key, value] : node.fields) {
    const auto it = ours.fields.find(key);
    if (it == ours.fields.end()) {
      ADD_FAILURE() << "Node read " << key << " = " << value
                    << ", which ThermalSLAM's reader does not give";
      continue;
    }
    EXPECT_TRUE(SameValue(value, it->second))
        << key << ": Node " << value << ", ThermalSLAM " << it->second;
  }
}

}  // namespace testing
}  // namespace thermal_slam
