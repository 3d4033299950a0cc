#ifndef THERMAL_SLAM_IO_CARMEN_LINE_PARSER_H_
#define THERMAL_SLAM_IO_CARMEN_LINE_PARSER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace thermal_slam {
namespace io {

// Parsing of single lines of CARMEN logs
// (carmen.sourceforge.net/logger_playback .html). A line is `NAME [contents]
// ipc_timestamp ipc_hostname logger_timestamp` with fields separated by blanks.
// Errors say what is wrong with the line; the caller adds the file and line
// number.

// The stamp of a line, parsed from its decimal text without going through a
// double, so microsecond stamps keep every digit.
struct CarmenStamp {
  // Nanoseconds since the epoch, rounded to the nearest nanosecond; nullopt if
  // the value does not fit into a signed 64-bit nanosecond count (|t| > ~292
  // years).
  std::optional<int64_t> nanoseconds;
};

// Parses decimal text ("1134864629.895182", "-0.04", "1.01893e+09", "3e-86") to
// nanoseconds. InvalidArgument for anything that is not a finite decimal
// number.
absl::StatusOr<CarmenStamp> ParseCarmenStamp(absl::string_view text);

// A planar pose as written in CARMEN lines.
struct CarmenPose {
  double x = 0.;
  double y = 0.;
  double theta = 0.;
};

// FLASER, RLASER (old format) or ROBOTLASER1.
struct CarmenLaserLine {
  std::string message;  // "FLASER", "RLASER" or "ROBOTLASER1"
  // Beam i points at start_angle + i * angular_resolution (radians, counter-
  // clockwise from the laser's x axis).
  double start_angle = 0.;
  double angular_resolution = 0.;
  // The sensor's maximum range as the line gives it; nullopt for old-format
  // lines, which do not have the field.
  std::optional<double> maximum_range;
  std::vector<float> ranges;      // as written (may hold NaN/inf/0)
  std::vector<float> remissions;  // empty unless one per range is given
  CarmenPose laser_pose;          // pose of the laser (odometry frame)
  CarmenPose robot_pose;          // odometry pose of the robot
  CarmenStamp ipc_timestamp;
};

// ODOM x y theta tv rv accel.
struct CarmenOdometryLine {
  CarmenPose pose;
  double translational_velocity = 0.;
  double rotational_velocity = 0.;
  double acceleration = 0.;
  CarmenStamp ipc_timestamp;
};

// Splits a line at blanks (spaces, tabs), dropping empty fields.
std::vector<absl::string_view> SplitCarmenFields(absl::string_view line);

// The beam geometry CARMEN assumes for old-format FLASER/RLASER lines, which do
// not store it (carmen_laser_get_fov / _angle_increment in CARMEN's laser
// interface, start angle -90 degrees): 180 and 181 beams are 1 degree apart,
// 360 and 361 beams 0.5 degree, 400 and 401 beams 0.25 degree; any other count
// spans 180 degrees in n-1 equal steps. So 181 and 361 beams span exactly
// -90..+90 degrees, while 180 beams end at +89 and 360 beams at +89.5 degrees.
double OldFormatAngularResolution(int num_readings);
constexpr double kOldFormatStartAngle = -1.5707963267948966;  // -pi/2

// 'fields' must start with the message name. The range fields accept "nan" and
// "inf" (they are the caller's to drop); every other field must be a finite
// number.
absl::StatusOr<CarmenLaserLine> ParseOldFormatLaserLine(
    const std::vector<absl::string_view>& fields);
absl::StatusOr<CarmenLaserLine> ParseRobotLaserLine(
    const std::vector<absl::string_view>& fields);
absl::StatusOr<CarmenOdometryLine> ParseOdometryLine(
    const std::vector<absl::string_view>& fields);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_CARMEN_LINE_PARSER_H_
