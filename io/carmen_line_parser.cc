#include "io/carmen_line_parser.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/math.h"

namespace thermal_slam {
namespace io {
namespace {

// Largest number of readings or remissions a line may announce; far above any
// real scanner, low enough that a corrupt count cannot make us allocate much.
constexpr int kMaxReadings = 1 << 20;

constexpr int64_t kNanosecondsPerSecond = 1000000000;

absl::Status FieldError(const std::vector<absl::string_view>& fields,
                        const size_t index, const absl::string_view what,
                        const absl::string_view expected) {
  return absl::InvalidArgumentError(
      absl::StrCat(fields[0], " field ", index, " (", what, ") is '",
                   fields[index], "', expected ", expected));
}

// A double from the whole of 'text'; non-finite values only if allowed.
bool ParseDouble(absl::string_view text, const bool allow_non_finite,
                 double* value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), *value);
  if (error != std::errc() || end != text.data() + text.size()) {
    // from_chars reports out-of-range for subnormal or huge values; those are
    // still numbers (e.g. a stamp written as 3.44e-86 is 0 for our purposes).
    if (error == std::errc::result_out_of_range &&
        end == text.data() + text.size()) {
      return allow_non_finite || std::isfinite(*value);
    }
    return false;
  }
  return allow_non_finite || std::isfinite(*value);
}

absl::Status ReadDouble(const std::vector<absl::string_view>& fields,
                        const size_t index, const absl::string_view what,
                        double* value) {
  if (!ParseDouble(fields[index], /*allow_non_finite=*/false, value)) {
    return FieldError(fields, index, what, "a finite number");
  }
  return absl::OkStatus();
}

absl::Status ReadCount(const std::vector<absl::string_view>& fields,
                       const size_t index, const absl::string_view what,
                       int* count) {
  const absl::string_view text = fields[index];
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), *count);
  if (error != std::errc() || end != text.data() + text.size() || *count < 0 ||
      *count > kMaxReadings) {
    return FieldError(fields, index, what,
                      absl::StrCat("a count in [0, ", kMaxReadings, "]"));
  }
  return absl::OkStatus();
}

absl::Status ReadFloats(const std::vector<absl::string_view>& fields,
                        const size_t first, const int count,
                        const absl::string_view what,
                        std::vector<float>* values) {
  values->resize(count);
  for (int i = 0; i < count; ++i) {
    double value;
    if (!ParseDouble(fields[first + i], /*allow_non_finite=*/true, &value)) {
      return FieldError(fields, first + i, what, "a number");
    }
    (*values)[i] = static_cast<float>(value);
  }
  return absl::OkStatus();
}

absl::Status ReadPose(const std::vector<absl::string_view>& fields,
                      const size_t first, const absl::string_view what,
                      CarmenPose* pose) {
  const std::string x = absl::StrCat(what, " x");
  const std::string y = absl::StrCat(what, " y");
  const std::string theta = absl::StrCat(what, " theta");
  if (absl::Status s = ReadDouble(fields, first, x, &pose->x); !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadDouble(fields, first + 1, y, &pose->y); !s.ok()) {
    return s;
  }
  return ReadDouble(fields, first + 2, theta, &pose->theta);
}

absl::Status ReadStamp(const std::vector<absl::string_view>& fields,
                       const size_t index, CarmenStamp* stamp) {
  absl::StatusOr<CarmenStamp> parsed = ParseCarmenStamp(fields[index]);
  if (!parsed.ok()) {
    return FieldError(fields, index, "ipc_timestamp", "a decimal number");
  }
  *stamp = *parsed;
  return absl::OkStatus();
}

absl::Status FieldCountError(const std::vector<absl::string_view>& fields,
                             const size_t expected,
                             const absl::string_view layout) {
  return absl::InvalidArgumentError(
      absl::StrCat(fields[0], " has ", fields.size(), " fields, expected ",
                   expected, " (", layout, ")"));
}

// Adds 'digit' to 'value' * 10; false on overflow of int64.
bool AppendDigit(const int digit, int64_t* value) {
  if (*value > (std::numeric_limits<int64_t>::max() - digit) / 10) {
    return false;
  }
  *value = *value * 10 + digit;
  return true;
}

}  // namespace

absl::StatusOr<CarmenStamp> ParseCarmenStamp(absl::string_view text) {
  const std::string original(text);
  auto invalid = [&original]() {
    return absl::InvalidArgumentError(
        absl::StrCat("'", original, "' is not a decimal number"));
  };
  bool negative = false;
  if (!text.empty() && (text.front() == '-' || text.front() == '+')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  // The significant digits, and where the decimal point sits among them.
  std::string digits;
  int64_t point = 0;
  bool seen_point = false;
  bool any_digit = false;
  size_t i = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      any_digit = true;
      if (digits.empty() && c == '0') {
        if (seen_point) --point;  // leading zero after the point
        continue;
      }
      digits.push_back(c);
      if (!seen_point) ++point;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      break;
    }
  }
  if (!any_digit) return invalid();
  if (i < text.size()) {
    if (text[i] != 'e' && text[i] != 'E') return invalid();
    ++i;
    bool exponent_negative = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
      exponent_negative = text[i] == '-';
      ++i;
    }
    if (i == text.size()) return invalid();
    int64_t exponent = 0;
    for (; i < text.size(); ++i) {
      if (text[i] < '0' || text[i] > '9') return invalid();
      // Beyond this every value is 0 or out of range anyway.
      if (exponent < 100000) exponent = exponent * 10 + (text[i] - '0');
    }
    point += exponent_negative ? -exponent : exponent;
  }
  // Shift the point by 9 places for nanoseconds and round half away from zero.
  point += 9;
  CarmenStamp stamp;
  int64_t value = 0;
  bool fits = true;
  for (int64_t k = 0; k < point && fits; ++k) {
    const int digit =
        k < static_cast<int64_t>(digits.size()) ? digits[k] - '0' : 0;
    fits = AppendDigit(digit, &value);
  }
  if (fits && point >= 0 && point < static_cast<int64_t>(digits.size()) &&
      digits[point] >= '5') {
    fits = value < std::numeric_limits<int64_t>::max();
    ++value;
  }
  if (fits) stamp.nanoseconds = negative ? -value : value;
  return stamp;
}

std::vector<absl::string_view> SplitCarmenFields(const absl::string_view line) {
  std::vector<absl::string_view> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

double OldFormatAngularResolution(const int num_readings) {
  switch (num_readings) {
    case 180:
    case 181:
      return common::kPi / 180.;
    case 360:
    case 361:
      return common::kPi / 360.;
    case 400:
    case 401:
      return common::kPi / 720.;
    default:
      return num_readings > 1 ? common::kPi / (num_readings - 1) : 0.;
  }
}

absl::StatusOr<CarmenLaserLine> ParseOldFormatLaserLine(
    const std::vector<absl::string_view>& fields) {
  constexpr absl::string_view kLayout =
      "NAME num_readings [range_readings] x y theta odom_x odom_y odom_theta "
      "ipc_timestamp ipc_hostname logger_timestamp";
  if (fields.size() < 2) return FieldCountError(fields, 11, kLayout);
  CarmenLaserLine line;
  line.message = std::string(fields[0]);
  int n = 0;
  if (absl::Status s = ReadCount(fields, 1, "num_readings", &n); !s.ok()) {
    return s;
  }
  const size_t expected = static_cast<size_t>(n) + 11;
  if (fields.size() != expected) {
    return FieldCountError(fields, expected, kLayout);
  }
  if (absl::Status s = ReadFloats(fields, 2, n, "range", &line.ranges);
      !s.ok()) {
    return s;
  }
  const size_t pose = 2 + n;
  if (absl::Status s = ReadPose(fields, pose, "laser pose", &line.laser_pose);
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ReadPose(fields, pose + 3, "odometry pose", &line.robot_pose);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadStamp(fields, pose + 6, &line.ipc_timestamp);
      !s.ok()) {
    return s;
  }
  line.start_angle = kOldFormatStartAngle;
  line.angular_resolution = OldFormatAngularResolution(n);
  return line;
}

absl::StatusOr<CarmenLaserLine> ParseRobotLaserLine(
    const std::vector<absl::string_view>& fields) {
  constexpr absl::string_view kLayout =
      "NAME laser_type start_angle field_of_view angular_resolution "
      "maximum_range accuracy remission_mode num_readings [range_readings] "
      "num_remissions [remissions] laser_pose_x laser_pose_y laser_pose_theta "
      "robot_pose_x robot_pose_y robot_pose_theta laser_tv laser_rv "
      "forward_safety_dist side_safety_dist turn_axis ipc_timestamp "
      "ipc_hostname logger_timestamp";
  if (fields.size() < 9) return FieldCountError(fields, 24, kLayout);
  CarmenLaserLine line;
  line.message = std::string(fields[0]);
  double field_of_view = 0.;
  double maximum_range = 0.;
  if (absl::Status s = ReadDouble(fields, 2, "start_angle", &line.start_angle);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadDouble(fields, 3, "field_of_view", &field_of_view);
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ReadDouble(fields, 4, "angular_resolution", &line.angular_resolution);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadDouble(fields, 5, "maximum_range", &maximum_range);
      !s.ok()) {
    return s;
  }
  line.maximum_range = maximum_range;
  int n = 0;
  if (absl::Status s = ReadCount(fields, 8, "num_readings", &n); !s.ok()) {
    return s;
  }
  if (fields.size() < static_cast<size_t>(n) + 10) {
    return FieldCountError(fields, static_cast<size_t>(n) + 24, kLayout);
  }
  int m = 0;
  if (absl::Status s = ReadCount(fields, 9 + n, "num_remissions", &m);
      !s.ok()) {
    return s;
  }
  const size_t expected = static_cast<size_t>(n) + m + 24;
  if (fields.size() != expected) {
    return FieldCountError(fields, expected, kLayout);
  }
  if (absl::Status s = ReadFloats(fields, 9, n, "range", &line.ranges);
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ReadFloats(fields, 10 + n, m, "remission", &line.remissions);
      !s.ok()) {
    return s;
  }
  // Remissions are only usable one per beam.
  if (m != n) line.remissions.clear();
  const size_t pose = 10 + n + m;
  if (absl::Status s = ReadPose(fields, pose, "laser pose", &line.laser_pose);
      !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ReadPose(fields, pose + 3, "robot pose", &line.robot_pose);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadStamp(fields, pose + 11, &line.ipc_timestamp);
      !s.ok()) {
    return s;
  }
  // Negative steps (a scanner turning clockwise) are fine; zero is not a scan.
  if (n > 1 && line.angular_resolution == 0.) {
    return FieldError(fields, 4, "angular_resolution", "a non-zero number");
  }
  return line;
}

absl::StatusOr<CarmenOdometryLine> ParseOdometryLine(
    const std::vector<absl::string_view>& fields) {
  constexpr absl::string_view kLayout =
      "ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp";
  if (fields.size() != 10) return FieldCountError(fields, 10, kLayout);
  CarmenOdometryLine line;
  if (absl::Status s = ReadPose(fields, 1, "pose", &line.pose); !s.ok()) {
    return s;
  }
  if (absl::Status s =
          ReadDouble(fields, 4, "tv", &line.translational_velocity);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadDouble(fields, 5, "rv", &line.rotational_velocity);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadDouble(fields, 6, "accel", &line.acceleration);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ReadStamp(fields, 7, &line.ipc_timestamp); !s.ok()) {
    return s;
  }
  return line;
}

}  // namespace io
}  // namespace thermal_slam
