#include "io/carmen_log_source.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/rigid_transform.h"
#include "sensor/no_return_codes.h"

namespace thermal_slam {
namespace io {
namespace {

// Reasons naming a file and line are listed one by one up to this many per
// source; later ones are counted under one summary reason so that a file full
// of garbage cannot grow the report without bound.
constexpr int64_t kMaxListedRejections = 20;

constexpr char kOdometrySuffix[] = "/odometry";
constexpr char kOdomMessage[] = "ODOM";
constexpr char kOdometryFrame[] = "odom";
constexpr char kCommentTopic[] = "#";

bool IsOldFormatLaser(const absl::string_view name) {
  return name == "FLASER" || name == "RLASER";
}

bool IsReadableLaser(const absl::string_view name) {
  return IsOldFormatLaser(name) || name == "ROBOTLASER1";
}

// CARMEN message names are upper-case words (PARAM, FLASER, ROBOTLASER1, ...).
bool IsMessageName(const absl::string_view name) {
  if (name.empty() || name[0] < 'A' || name[0] > 'Z') return false;
  for (const char c : name) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) {
      return false;
    }
  }
  return true;
}

sensor::OdometryData MakeOdometry(const common::Time time,
                                  const CarmenPose& pose) {
  sensor::OdometryData odometry;
  odometry.time = time;
  odometry.frame_id = kOdometryFrame;
  odometry.pose = common::Rigid3d::FromRigid2(
      common::Rigid2d(Eigen::Vector2d(pose.x, pose.y), pose.theta));
  return odometry;
}

}  // namespace

absl::StatusOr<std::unique_ptr<CarmenLogSource>> CarmenLogSource::Create(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& input_paths) {
  const proto::CarmenSourceOptions& carmen = options.source().carmen();
  const std::string& topic = options.sensors().laser().topic();
  const std::string& message = carmen.laser_message();
  std::unique_ptr<CarmenLogSource> source(new CarmenLogSource());
  if (IsReadableLaser(topic)) {
    if (!message.empty() && message != topic) {
      return absl::InvalidArgumentError(absl::StrCat(
          "sensors.laser.topic is '", topic,
          "' but source.carmen.laser_message is '", message,
          "': they name different CARMEN lasers (leave laser_message empty or "
          "make them agree)"));
    }
    source->laser_message_ = topic;
  } else {
    if (!IsReadableLaser(message)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "source.carmen.laser_message is '", message,
          "', expected FLASER, RLASER or ROBOTLASER1 (or name one of them in "
          "sensors.laser.topic)"));
    }
    source->laser_message_ = message;
  }
  source->laser_sensor_id_ = topic.empty() ? source->laser_message_ : topic;

  const std::string& odometry = options.sensors().odometry().topic();
  const std::string in_laser_lines =
      absl::StrCat(source->laser_message_, kOdometrySuffix);
  if (odometry.empty()) {
    source->odometry_source_ = OdometrySource::kNone;
  } else if (odometry == kOdomMessage) {
    source->odometry_source_ = OdometrySource::kOdomLines;
  } else if (odometry == in_laser_lines) {
    source->odometry_source_ = OdometrySource::kLaserLines;
  } else {
    return absl::InvalidArgumentError(absl::StrCat(
        "sensors.odometry.topic is '", odometry,
        "'; a CARMEN log offers '' (none), 'ODOM' (the ODOM lines) or '",
        in_laser_lines, "' (the odometry in the laser lines)"));
  }
  source->odometry_sensor_id_ = odometry;

  source->laser_ = options.sensors().laser();
  const proto::LaserOptions& laser = source->laser_;
  if (!(laser.min_range() >= 0.) || !(laser.max_range() > laser.min_range())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sensors.laser.min_range (", laser.min_range(), ") and max_range (",
        laser.max_range(), ") must satisfy 0 <= min_range < max_range"));
  }
  source->order_by_line_ = carmen.order_by_line();
  if (source->order_by_line_) {
    if (!(carmen.stamp_step_seconds() > 0.) ||
        !(carmen.max_stamp_jump_seconds() > 0.)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "source.carmen.stamp_step_seconds (", carmen.stamp_step_seconds(),
          ") and max_stamp_jump_seconds (", carmen.max_stamp_jump_seconds(),
          ") must be positive"));
    }
    const common::Duration step =
        common::FromSeconds(carmen.stamp_step_seconds());
    if (step.count() <= 0) {
      return absl::InvalidArgumentError(
          "source.carmen.stamp_step_seconds is below one nanosecond");
    }
    source->clock_ = std::make_unique<CarmenLineClock>(
        step, common::FromSeconds(carmen.max_stamp_jump_seconds()));
  }

  if (input_paths.empty()) {
    return absl::InvalidArgumentError("the CARMEN source needs an input file");
  }
  for (const std::string& path : input_paths) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      return absl::NotFoundError(
          absl::StrCat("CARMEN log '", path, "' does not exist"));
    }
    const auto size = std::filesystem::file_size(path, error);
    if (!error) source->total_bytes_ += static_cast<int64_t>(size);
  }
  source->paths_ = input_paths;
  return source;
}

absl::StatusOr<std::optional<sensor::SensorMessage>> CarmenLogSource::Next() {
  if (pending_.empty()) {
    const absl::StatusOr<bool> read = ReadMessages();
    if (!read.ok()) return read.status();
    if (!*read) return std::nullopt;
  }
  sensor::SensorMessage message = std::move(pending_.front());
  pending_.pop_front();
  return message;
}

double CarmenLogSource::Progress() const {
  if (finished_) return 1.;
  if (total_bytes_ <= 0) return 0.;
  const int64_t current = reader_ != nullptr ? reader_->file_offset() : 0;
  const double progress = static_cast<double>(finished_bytes_ + current) /
                          static_cast<double>(total_bytes_);
  return progress > 1. ? 1. : progress;
}

absl::StatusOr<bool> CarmenLogSource::ReadMessages() {
  std::string line;
  while (pending_.empty()) {
    if (!error_.ok()) return error_;
    if (finished_) return false;
    if (reader_ == nullptr) {
      if (next_path_ == paths_.size()) {
        finished_ = true;
        return false;
      }
      absl::StatusOr<std::unique_ptr<TextLineReader>> reader =
          TextLineReader::Open(paths_[next_path_]);
      if (!reader.ok()) {
        error_ = reader.status();
        return error_;
      }
      reader_ = std::move(*reader);
      if (clock_ != nullptr) clock_->StartFile();
    }
    const absl::StatusOr<bool> got = reader_->ReadLine(&line);
    if (!got.ok()) {
      error_ = got.status();
      return error_;
    }
    if (!*got) {
      finished_bytes_ += reader_->file_size();
      reader_.reset();
      ++next_path_;
      continue;
    }
    ++stats_.lines;
    if (std::memchr(line.data(), '\0', line.size()) != nullptr) {
      error_ = absl::InvalidArgumentError(
          absl::StrCat(Position(),
                       ": a NUL byte: this is binary data, not a CARMEN text "
                       "log; the lines before it were read"));
      return error_;
    }
    ProcessLine(line);
  }
  return true;
}

std::string CarmenLogSource::Position() const {
  return reader_ == nullptr
             ? std::string("(no file)")
             : absl::StrCat(reader_->path(), ":", reader_->line_number());
}

void CarmenLogSource::RejectMalformed(const std::string& sensor_id,
                                      const std::string& what) {
  ++stats_.malformed_lines;
  if (listed_rejections_ < kMaxListedRejections) {
    ++listed_rejections_;
    report_.CountRejected(
        sensor_id, absl::StrCat("malformed line ", Position(), ": ", what));
  } else {
    report_.CountRejected(
        sensor_id, "malformed line (further ones not listed one by one)");
  }
}

void CarmenLogSource::ProcessLine(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t");
  if (first == std::string::npos) {
    ++stats_.blank_lines;
    return;
  }
  if (line[first] == '#') {
    ++stats_.comment_lines;
    report_.CountRejected(kCommentTopic, "comment line, skipped");
    return;
  }
  const std::vector<absl::string_view> fields = SplitCarmenFields(line);
  const absl::string_view name = fields[0];
  if (!IsMessageName(name)) {
    RejectMalformed("(unknown)",
                    absl::StrCat("'", name.substr(0, 32),
                                 "' is not a CARMEN message name"));
    return;
  }
  if (name == laser_message_) {
    ProcessLaserLine(fields);
    return;
  }
  if (name == kOdomMessage && odometry_source_ == OdometrySource::kOdomLines) {
    ProcessOdometryLine(fields);
    return;
  }
  const std::string skipped(name);
  ++stats_.skipped_by_message[skipped];
  std::string reason;
  if (skipped == kOdomMessage) {
    reason = "skipped: sensors.odometry.topic does not select ODOM";
  } else if (IsReadableLaser(skipped)) {
    reason = absl::StrCat("skipped: the laser read is ", laser_message_);
  } else {
    reason = "skipped: not read by the CARMEN source";
  }
  report_.CountRejected(skipped, reason);
}

std::optional<common::Time> CarmenLogSource::StampFor(
    const std::string& sensor_id, const CarmenStamp& stamp) {
  if (order_by_line_) {
    bool trusted = false;
    const common::Time time = clock_->Stamp(stamp.nanoseconds, &trusted);
    if (!trusted) ++stats_.replaced_stamps[sensor_id];
    return time;
  }
  if (!stamp.nanoseconds.has_value()) {
    RejectMalformed(sensor_id, "ipc_timestamp out of the 64-bit range");
    return std::nullopt;
  }
  const common::Time time = common::FromNanoseconds(*stamp.nanoseconds);
  const auto last = last_stamp_.find(sensor_id);
  if (last != last_stamp_.end() && time <= last->second) {
    report_.CountRejected(
        sensor_id, "stamp not after the previous message of this sensor");
    return std::nullopt;
  }
  last_stamp_[sensor_id] = time;
  return time;
}

void CarmenLogSource::ProcessLaserLine(
    const std::vector<absl::string_view>& fields) {
  absl::StatusOr<CarmenLaserLine> parsed = IsOldFormatLaser(fields[0])
                                               ? ParseOldFormatLaserLine(fields)
                                               : ParseRobotLaserLine(fields);
  if (!parsed.ok()) {
    RejectMalformed(laser_sensor_id_, std::string(parsed.status().message()));
    return;
  }
  const CarmenLaserLine& line = *parsed;
  const std::optional<common::Time> time =
      StampFor(laser_sensor_id_, line.ipc_timestamp);
  if (!time.has_value()) return;

  double max_range = laser_.max_range();
  if (line.maximum_range.has_value() && *line.maximum_range > 0. &&
      *line.maximum_range < max_range) {
    max_range = *line.maximum_range;
  }
  sensor::LaserScan scan;
  scan.time = *time;
  scan.frame_id = line.message;
  scan.has_intensities = !line.remissions.empty();
  scan.num_beams = static_cast<int>(line.ranges.size());
  scan.beams.reserve(line.ranges.size());
  int64_t non_finite = 0, not_positive = 0, too_close = 0, too_far = 0,
          no_return = 0;
  for (size_t i = 0; i < line.ranges.size(); ++i) {
    const float range = line.ranges[i];
    if (!std::isfinite(range)) {
      ++non_finite;
    } else if (range <= 0.f) {
      ++not_positive;
    } else if (range < laser_.min_range()) {
      ++too_close;
    } else if (range >= max_range) {
      ++too_far;
    } else if (sensor::IsNoReturnCode(laser_, range)) {
      ++no_return;
    } else {
      sensor::LaserBeam beam;
      beam.angle = static_cast<float>(
          line.start_angle + static_cast<double>(i) * line.angular_resolution);
      beam.range = range;
      beam.intensity = scan.has_intensities ? line.remissions[i] : 0.f;
      beam.time_offset = 0.f;
      scan.beams.push_back(beam);
    }
  }
  report_.CountDroppedBeams(laser_sensor_id_, "NaN or inf", non_finite);
  report_.CountDroppedBeams(laser_sensor_id_, "zero or negative", not_positive);
  report_.CountDroppedBeams(laser_sensor_id_, "below sensors.laser.min_range",
                            too_close);
  report_.CountDroppedBeams(laser_sensor_id_, "at or beyond the max range",
                            too_far);
  report_.CountDroppedBeams(laser_sensor_id_,
                            "a no-return code (sensors.laser.no_return_codes)",
                            no_return);
  // The line's odometry first: with the same stamp, the collator keeps this
  // order, so the scan's pose prediction already has the odometry measured
  // with it (with sparse scans, the last reading before it is a whole step
  // old).
  if (odometry_source_ == OdometrySource::kLaserLines) {
    report_.CountMessage(odometry_sensor_id_);
    pending_.push_back(sensor::SensorMessage{
        odometry_sensor_id_, MakeOdometry(*time, line.robot_pose)});
  }
  report_.CountMessage(laser_sensor_id_);
  pending_.push_back(sensor::SensorMessage{laser_sensor_id_, std::move(scan)});
}

void CarmenLogSource::ProcessOdometryLine(
    const std::vector<absl::string_view>& fields) {
  absl::StatusOr<CarmenOdometryLine> parsed = ParseOdometryLine(fields);
  if (!parsed.ok()) {
    RejectMalformed(odometry_sensor_id_,
                    std::string(parsed.status().message()));
    return;
  }
  const std::optional<common::Time> time =
      StampFor(odometry_sensor_id_, parsed->ipc_timestamp);
  if (!time.has_value()) return;
  report_.CountMessage(odometry_sensor_id_);
  pending_.push_back(sensor::SensorMessage{odometry_sensor_id_,
                                           MakeOdometry(*time, parsed->pose)});
}

void RegisterCarmenLogSource() {
  sensor::RegisterSensorSource(
      "carmen",
      [](const proto::ThermalSlamOptions& options,
         const std::vector<std::string>& input_paths)
          -> absl::StatusOr<std::unique_ptr<sensor::SensorSource>> {
        absl::StatusOr<std::unique_ptr<CarmenLogSource>> source =
            CarmenLogSource::Create(options, input_paths);
        if (!source.ok()) return source.status();
        return std::unique_ptr<sensor::SensorSource>(std::move(*source));
      });
}

}  // namespace io
}  // namespace thermal_slam
