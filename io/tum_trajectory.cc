#include "io/tum_trajectory.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "io/atomic_file.h"

namespace thermal_slam {
namespace io {
namespace {

// Quaternions off unit norm by more than this are taken as damage, not as
// rounding of the printed digits.
constexpr double kQuaternionNormTolerance = 1e-2;

// "123.456" -> nanoseconds, exactly for up to 9 decimals; false otherwise.
bool ParseStamp(const std::string& text, common::Time* time) {
  const std::vector<std::string> parts = absl::StrSplit(text, '.');
  int64_t seconds = 0;
  if (parts.size() <= 2 && !parts[0].empty() && parts[0][0] != '-' &&
      absl::SimpleAtoi(parts[0], &seconds)) {
    int64_t nanoseconds = 0;
    if (parts.size() == 2) {
      const std::string& fraction = parts[1];
      if (fraction.size() > 9) return false;
      for (const char c : fraction) {
        if (!absl::ascii_isdigit(static_cast<unsigned char>(c))) return false;
      }
      std::string padded = fraction + std::string(9 - fraction.size(), '0');
      if (!absl::SimpleAtoi(padded, &nanoseconds)) return false;
    }
    *time = common::FromNanoseconds(seconds * 1000000000 + nanoseconds);
    return true;
  }
  return false;
}

}  // namespace

std::string ToTumLine(const TimedPose& pose) {
  const Eigen::Vector3d& t = pose.pose.translation();
  const Eigen::Quaterniond& q = pose.pose.rotation();
  return absl::StrFormat("%s %.9f %.9f %.9f %.9f %.9f %.9f %.9f",
                         common::ToString(pose.time), t.x(), t.y(), t.z(),
                         q.x(), q.y(), q.z(), q.w());
}

absl::Status WriteTumTrajectory(const std::string& path,
                                const std::vector<TimedPose>& poses) {
  std::string text;
  text.reserve(poses.size() * 120);
  for (const TimedPose& pose : poses)
    absl::StrAppend(&text, ToTumLine(pose), "\n");
  return WriteFileAtomically(path, text);
}

absl::StatusOr<std::vector<TimedPose>> ParseTumTrajectory(
    const std::string& text, const std::string& name) {
  std::vector<TimedPose> poses;
  int line_number = 0;
  for (const absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_number;
    const std::string line(absl::StripAsciiWhitespace(raw));
    if (line.empty() || line[0] == '#') continue;
    const auto error = [&](const std::string& what) {
      return absl::InvalidArgumentError(
          absl::StrFormat("%s:%d: %s in '%s'", name, line_number, what, line));
    };
    const std::vector<std::string> fields =
        absl::StrSplit(line, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    if (fields.size() != 8) {
      return error(absl::StrFormat(
          "expected 8 fields 't x y z qx qy qz qw', found %d", fields.size()));
    }
    TimedPose pose;
    if (!ParseStamp(fields[0], &pose.time)) {
      double seconds;
      if (!absl::SimpleAtod(fields[0], &seconds) || !std::isfinite(seconds) ||
          seconds < 0.) {
        return error(absl::StrCat("bad time stamp '", fields[0], "'"));
      }
      pose.time = common::TimeFromSeconds(seconds);
    }
    double values[7];
    for (int i = 0; i < 7; ++i) {
      if (!absl::SimpleAtod(fields[i + 1], &values[i]) ||
          !std::isfinite(values[i])) {
        return error(absl::StrFormat("field %d ('%s') is not a finite number",
                                     i + 2, fields[i + 1]));
      }
    }
    Eigen::Quaterniond q(values[6], values[3], values[4], values[5]);
    if (std::abs(q.norm() - 1.) > kQuaternionNormTolerance) {
      return error(absl::StrFormat("quaternion norm %g is not 1", q.norm()));
    }
    pose.pose = common::Rigid3d(
        Eigen::Vector3d(values[0], values[1], values[2]), q.normalized());
    poses.push_back(pose);
  }
  return poses;
}

absl::StatusOr<std::vector<TimedPose>> ReadTumTrajectory(
    const std::string& path) {
  std::ifstream stream(path);
  if (!stream)
    return absl::NotFoundError(absl::StrCat("cannot open '", path, "'"));
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return ParseTumTrajectory(buffer.str(), path);
}

}  // namespace io
}  // namespace thermal_slam
