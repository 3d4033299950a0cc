#include "io/ros2_messages.h"

#include <initializer_list>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "io/cdr.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr uint32_t kNegativeStamp = UINT32_MAX;

// The ROS 2 .msg texts (comments dropped) of every type used here.
constexpr char kTime[] = "int32 sec\nuint32 nanosec\n";
constexpr char kHeader[] = "builtin_interfaces/Time stamp\nstring frame_id\n";
constexpr char kVector3[] = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr char kPoint[] = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr char kQuaternion[] =
    "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
constexpr char kPose[] = "Point position\nQuaternion orientation\n";
constexpr char kPoseWithCovariance[] = "Pose pose\nfloat64[36] covariance\n";
constexpr char kTwist[] = "Vector3 linear\nVector3 angular\n";
constexpr char kTwistWithCovariance[] = "Twist twist\nfloat64[36] covariance\n";
constexpr char kLaserEcho[] = "float32[] echoes\n";
constexpr char kRegionOfInterest[] =
    "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\n"
    "bool do_rectify\n";
constexpr char kMapMetaData[] =
    "builtin_interfaces/Time map_load_time\nfloat32 resolution\n"
    "uint32 width\nuint32 height\ngeometry_msgs/Pose origin\n";
constexpr char kPointField[] =
    "uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\n"
    "uint8 UINT16  = 4\nuint8 INT32   = 5\nuint8 UINT32  = 6\n"
    "uint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n"
    "string name\nuint32 offset\nuint8 datatype\nuint32 count\n";

constexpr char kScanFields[] =
    "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\n"
    "float32 angle_increment\nfloat32 time_increment\nfloat32 scan_time\n"
    "float32 range_min\nfloat32 range_max\n";

// A definition and its dependencies in ros2msg form.
std::string Definition(
    const std::string& main,
    std::initializer_list<std::pair<const char*, const char*>> dependencies) {
  std::string text = main;
  for (const auto& [name, body] : dependencies) {
    absl::StrAppend(&text, std::string(80, '='), "\nMSG: ", name, "\n", body);
  }
  return text;
}

const std::pair<const char*, const char*> kHeaderDependencies[] = {
    {"std_msgs/Header", kHeader}, {"builtin_interfaces/Time", kTime}};

std::string WithHeader(
    const std::string& main,
    std::initializer_list<std::pair<const char*, const char*>> more = {}) {
  std::string text = Definition(main, more);
  for (const auto& [name, body] : kHeaderDependencies) {
    absl::StrAppend(&text, std::string(80, '='), "\nMSG: ", name, "\n", body);
  }
  return text;
}

// --- One field list per type, for reading and writing (A: CdrReader or
// CdrWriter). Each returns false once the reader failed.

template <typename A>
bool Fields(A& a, ros::Time& time, const char* field) {
  if constexpr (A::kReading) {
    int32_t sec = 0;
    if (!a.Value(field, sec) || !a.Value(field, time.nsec)) return false;
    // Negative seconds (before 1970) cannot be a ROS 1 time: marked as sec 0
    // with an impossible nsec, rejected by Decode().
    if (sec < 0) time.nsec = kNegativeStamp;
    time.sec = sec < 0 ? 0 : static_cast<uint32_t>(sec);
    return true;
  } else {
    const int32_t sec = static_cast<int32_t>(time.sec);
    return a.Value(field, sec) && a.Value(field, time.nsec);
  }
}

template <typename A>
bool Fields(A& a, std_msgs::Header& header) {
  return Fields(a, header.stamp, "header.stamp") &&
         a.String("header.frame_id", header.frame_id);
}

template <typename A, typename V>
bool Xyz(A& a, V& v, const char* field) {
  return a.Value(field, v.x) && a.Value(field, v.y) && a.Value(field, v.z);
}

template <typename A, typename Q>
bool Quaternion(A& a, Q& q, const char* field) {
  return Xyz(a, q, field) && a.Value(field, q.w);
}

template <typename A>
bool Fields(A& a, geometry_msgs::Pose& pose) {
  return Xyz(a, pose.position, "pose.position") &&
         Quaternion(a, pose.orientation, "pose.orientation");
}

template <typename A, typename Scan>
bool ScanFields(A& a, Scan& m) {
  return Fields(a, m.header) && a.Value("angle_min", m.angle_min) &&
         a.Value("angle_max", m.angle_max) &&
         a.Value("angle_increment", m.angle_increment) &&
         a.Value("time_increment", m.time_increment) &&
         a.Value("scan_time", m.scan_time) &&
         a.Value("range_min", m.range_min) && a.Value("range_max", m.range_max);
}

template <typename A>
bool Fields(A& a, sensor_msgs::LaserScan& m) {
  return ScanFields(a, m) && a.Sequence("ranges", m.ranges) &&
         a.Sequence("intensities", m.intensities);
}

template <typename A>
bool Echoes(A& a, std::vector<sensor_msgs::LaserEcho>& echoes,
            const char* field) {
  uint32_t count = static_cast<uint32_t>(echoes.size());
  // Each element holds at least its own uint32 count.
  if (!a.Count(field, 4, count)) return false;
  if constexpr (A::kReading) echoes.resize(count);
  for (auto& echo : echoes) {
    if (!a.Sequence(field, echo.echoes)) return false;
  }
  return true;
}

template <typename A>
bool Fields(A& a, sensor_msgs::MultiEchoLaserScan& m) {
  return ScanFields(a, m) && Echoes(a, m.ranges, "ranges") &&
         Echoes(a, m.intensities, "intensities");
}

template <typename A>
bool Fields(A& a, sensor_msgs::Imu& m) {
  return Fields(a, m.header) && Quaternion(a, m.orientation, "orientation") &&
         a.Array("orientation_covariance", m.orientation_covariance) &&
         Xyz(a, m.angular_velocity, "angular_velocity") &&
         a.Array("angular_velocity_covariance",
                 m.angular_velocity_covariance) &&
         Xyz(a, m.linear_acceleration, "linear_acceleration") &&
         a.Array("linear_acceleration_covariance",
                 m.linear_acceleration_covariance);
}

template <typename A>
bool Fields(A& a, sensor_msgs::Image& m) {
  return Fields(a, m.header) && a.Value("height", m.height) &&
         a.Value("width", m.width) && a.String("encoding", m.encoding) &&
         a.Value("is_bigendian", m.is_bigendian) && a.Value("step", m.step) &&
         a.Sequence("data", m.data);
}

template <typename A>
bool Fields(A& a, sensor_msgs::CameraInfo& m) {
  return Fields(a, m.header) && a.Value("height", m.height) &&
         a.Value("width", m.width) &&
         a.String("distortion_model", m.distortion_model) &&
         a.Sequence("d", m.D) && a.Array("k", m.K) && a.Array("r", m.R) &&
         a.Array("p", m.P) && a.Value("binning_x", m.binning_x) &&
         a.Value("binning_y", m.binning_y) &&
         a.Value("roi.x_offset", m.roi.x_offset) &&
         a.Value("roi.y_offset", m.roi.y_offset) &&
         a.Value("roi.height", m.roi.height) &&
         a.Value("roi.width", m.roi.width) &&
         a.Value("roi.do_rectify", m.roi.do_rectify);
}

template <typename A>
bool Fields(A& a, nav_msgs::Odometry& m) {
  return Fields(a, m.header) && a.String("child_frame_id", m.child_frame_id) &&
         Fields(a, m.pose.pose) &&
         a.Array("pose.covariance", m.pose.covariance) &&
         Xyz(a, m.twist.twist.linear, "twist.twist.linear") &&
         Xyz(a, m.twist.twist.angular, "twist.twist.angular") &&
         a.Array("twist.covariance", m.twist.covariance);
}

template <typename A>
bool Fields(A& a, geometry_msgs::PoseStamped& m) {
  return Fields(a, m.header) && Fields(a, m.pose);
}

template <typename A>
bool Fields(A& a, nav_msgs::OccupancyGrid& m) {
  return Fields(a, m.header) &&
         Fields(a, m.info.map_load_time, "info.map_load_time") &&
         a.Value("info.resolution", m.info.resolution) &&
         a.Value("info.width", m.info.width) &&
         a.Value("info.height", m.info.height) && Fields(a, m.info.origin) &&
         a.Sequence("data", m.data);
}

template <typename A>
bool Fields(A& a, sensor_msgs::PointCloud2& m) {
  if (!Fields(a, m.header) || !a.Value("height", m.height) ||
      !a.Value("width", m.width)) {
    return false;
  }
  uint32_t count = static_cast<uint32_t>(m.fields.size());
  // A PointField is at least a string length and three numbers.
  if (!a.Count("fields", 13, count)) return false;
  if constexpr (A::kReading) m.fields.resize(count);
  for (auto& field : m.fields) {
    if (!a.String("fields.name", field.name) ||
        !a.Value("fields.offset", field.offset) ||
        !a.Value("fields.datatype", field.datatype) ||
        !a.Value("fields.count", field.count)) {
      return false;
    }
  }
  return a.Value("is_bigendian", m.is_bigendian) &&
         a.Value("point_step", m.point_step) &&
         a.Value("row_step", m.row_step) && a.Sequence("data", m.data) &&
         a.Value("is_dense", m.is_dense);
}

template <typename T>
absl::Status Decode(const uint8_t* data, size_t size, T* message) {
  absl::StatusOr<CdrReader> reader = CdrReader::Create(data, size);
  if (!reader.ok()) return reader.status();
  *message = T();
  Fields(*reader, *message);
  if (absl::Status s = reader->Finish(); !s.ok()) {
    return absl::DataLossError(
        absl::StrCat(Ros2TypeName<T>(), " of ", size, " bytes: ", s.message()));
  }
  if (message->header.stamp.sec == 0 &&
      message->header.stamp.nsec == kNegativeStamp) {
    return absl::InvalidArgumentError("header stamp is negative");
  }
  return absl::OkStatus();
}

template <typename T>
std::vector<uint8_t> Encode(const T& message, bool big_endian) {
  CdrWriter writer(big_endian);
  // The field lists take non-const references; the writer only reads them.
  Fields(writer, const_cast<T&>(message));
  return writer.Release();
}

}  // namespace

#define THERMAL_SLAM_ROS2_MESSAGE(Type, name, definition)                \
  template <>                                                            \
  const char* Ros2TypeName<Type>() {                                     \
    return name;                                                         \
  }                                                                      \
  template <>                                                            \
  const char* Ros2Definition<Type>() {                                   \
    static const std::string* text = new std::string(definition);        \
    return text->c_str();                                                \
  }                                                                      \
  template <>                                                            \
  absl::Status DecodeRos2<Type>(const uint8_t* data, size_t size,        \
                                Type* message) {                         \
    return Decode(data, size, message);                                  \
  }                                                                      \
  template <>                                                            \
  std::vector<uint8_t> EncodeRos2<Type>(const Type& message, bool big) { \
    return Encode(message, big);                                         \
  }

THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::LaserScan, "sensor_msgs/msg/LaserScan",
    WithHeader(absl::StrCat(kScanFields,
                            "float32[] ranges\nfloat32[] intensities\n")))
THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::MultiEchoLaserScan, "sensor_msgs/msg/MultiEchoLaserScan",
    WithHeader(absl::StrCat(kScanFields,
                            "LaserEcho[] ranges\nLaserEcho[] intensities\n"),
               {{"sensor_msgs/LaserEcho", kLaserEcho}}))
THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::Imu, "sensor_msgs/msg/Imu",
    WithHeader("std_msgs/Header header\n"
               "geometry_msgs/Quaternion orientation\n"
               "float64[9] orientation_covariance\n"
               "geometry_msgs/Vector3 angular_velocity\n"
               "float64[9] angular_velocity_covariance\n"
               "geometry_msgs/Vector3 linear_acceleration\n"
               "float64[9] linear_acceleration_covariance\n",
               {{"geometry_msgs/Quaternion", kQuaternion},
                {"geometry_msgs/Vector3", kVector3}}))
THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::Image, "sensor_msgs/msg/Image",
    WithHeader("std_msgs/Header header\nuint32 height\nuint32 width\n"
               "string encoding\nuint8 is_bigendian\nuint32 step\n"
               "uint8[] data\n"))
THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::CameraInfo, "sensor_msgs/msg/CameraInfo",
    WithHeader("std_msgs/Header header\nuint32 height\nuint32 width\n"
               "string distortion_model\nfloat64[] d\nfloat64[9] k\n"
               "float64[9] r\nfloat64[12] p\nuint32 binning_x\n"
               "uint32 binning_y\nRegionOfInterest roi\n",
               {{"sensor_msgs/RegionOfInterest", kRegionOfInterest}}))
THERMAL_SLAM_ROS2_MESSAGE(
    nav_msgs::Odometry, "nav_msgs/msg/Odometry",
    WithHeader("std_msgs/Header header\nstring child_frame_id\n"
               "geometry_msgs/PoseWithCovariance pose\n"
               "geometry_msgs/TwistWithCovariance twist\n",
               {{"geometry_msgs/PoseWithCovariance", kPoseWithCovariance},
                {"geometry_msgs/Pose", kPose},
                {"geometry_msgs/Point", kPoint},
                {"geometry_msgs/Quaternion", kQuaternion},
                {"geometry_msgs/TwistWithCovariance", kTwistWithCovariance},
                {"geometry_msgs/Twist", kTwist},
                {"geometry_msgs/Vector3", kVector3}}))
THERMAL_SLAM_ROS2_MESSAGE(
    geometry_msgs::PoseStamped, "geometry_msgs/msg/PoseStamped",
    WithHeader("std_msgs/Header header\nPose pose\n",
               {{"geometry_msgs/Pose", kPose},
                {"geometry_msgs/Point", kPoint},
                {"geometry_msgs/Quaternion", kQuaternion}}))
THERMAL_SLAM_ROS2_MESSAGE(
    nav_msgs::OccupancyGrid, "nav_msgs/msg/OccupancyGrid",
    WithHeader("std_msgs/Header header\nMapMetaData info\nint8[] data\n",
               {{"nav_msgs/MapMetaData", kMapMetaData},
                {"geometry_msgs/Pose", kPose},
                {"geometry_msgs/Point", kPoint},
                {"geometry_msgs/Quaternion", kQuaternion}}))
THERMAL_SLAM_ROS2_MESSAGE(
    sensor_msgs::PointCloud2, "sensor_msgs/msg/PointCloud2",
    WithHeader("std_msgs/Header header\nuint32 height\nuint32 width\n"
               "PointField[] fields\nbool is_bigendian\nuint32 point_step\n"
               "uint32 row_step\nuint8[] data\nbool is_dense\n",
               {{"sensor_msgs/PointField", kPointField}}))

#undef THERMAL_SLAM_ROS2_MESSAGE

}  // namespace io
}  // namespace thermal_slam
