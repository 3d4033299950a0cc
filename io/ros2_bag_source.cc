#include "io/ros2_bag_source.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "io/mcap_reader.h"
#include "io/ros2_messages.h"
#include "io/rosbag2_db3.h"

namespace thermal_slam {
namespace io {
namespace {

class McapFileReader : public Ros2FileReader {
 public:
  explicit McapFileReader(std::unique_ptr<McapReader> reader)
      : reader_(std::move(reader)) {}
  absl::StatusOr<std::optional<Ros2RawMessage>> Next() override {
    absl::StatusOr<std::optional<McapMessage>> next = reader_->Next();
    if (!next.ok()) return next.status();
    if (!next->has_value()) return std::nullopt;
    McapMessage& message = **next;
    return Ros2RawMessage{
        std::move(message.topic), std::move(message.schema_name),
        std::move(message.message_encoding),
        common::FromNanoseconds(static_cast<int64_t>(message.log_time)),
        std::move(message.data)};
  }
  double Progress() const override { return reader_->Progress(); }

 private:
  std::unique_ptr<McapReader> reader_;
};

class Db3FileReader : public Ros2FileReader {
 public:
  explicit Db3FileReader(std::unique_ptr<Db3Reader> reader)
      : reader_(std::move(reader)) {}
  absl::StatusOr<std::optional<Ros2RawMessage>> Next() override {
    absl::StatusOr<std::optional<Db3Message>> next = reader_->Next();
    if (!next.ok()) return next.status();
    if (!next->has_value()) return std::nullopt;
    Db3Message& message = **next;
    return Ros2RawMessage{std::move(message.topic), std::move(message.type),
                          std::move(message.serialization_format),
                          common::FromNanoseconds(message.timestamp),
                          std::move(message.data)};
  }
  double Progress() const override {
    return reader_->total_messages() <= 0
               ? 0.
               : std::min(1., static_cast<double>(reader_->read()) /
                                  reader_->total_messages());
  }

 private:
  std::unique_ptr<Db3Reader> reader_;
};

// "sensor_msgs/msg/Imu" and "sensor_msgs/Imu" name the same type.
std::string WithoutMsg(const std::string& type) {
  return absl::StrReplaceAll(type, {{"/msg/", "/"}});
}

template <typename T>
absl::Status Decode(const Ros2RawMessage& raw, const std::string& position,
                    T* message) {
  if (WithoutMsg(raw.type) != WithoutMsg(Ros2TypeName<T>())) {
    return absl::InvalidArgumentError(
        absl::StrCat("type ", raw.type, " is not ", Ros2TypeName<T>()));
  }
  if (raw.encoding != "cdr") {
    return absl::InvalidArgumentError(
        absl::StrCat("encoding '", raw.encoding, "' is not cdr"));
  }
  const absl::Status status =
      DecodeRos2(raw.data.data(), raw.data.size(), message);
  if (absl::IsDataLoss(status)) {
    return absl::DataLossError(
        absl::StrCat(position, ": damaged message: ", status.message()));
  }
  return status;
}

}  // namespace

absl::StatusOr<std::unique_ptr<Ros2FileReader>> OpenRos2File(
    const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe.is_open()) {
    return absl::NotFoundError(
        absl::StrCat(path, ": no such file (ROS 2 source)"));
  }
  char first = 0;
  probe.read(&first, 1);
  if (static_cast<unsigned char>(first) == 0x89) {
    absl::StatusOr<std::unique_ptr<McapReader>> reader = McapReader::Open(path);
    if (!reader.ok()) return reader.status();
    return std::unique_ptr<Ros2FileReader>(
        std::make_unique<McapFileReader>(std::move(*reader)));
  }
  if (first == 'S') {
    absl::StatusOr<std::unique_ptr<Db3Reader>> reader = Db3Reader::Open(path);
    if (!reader.ok()) return reader.status();
    return std::unique_ptr<Ros2FileReader>(
        std::make_unique<Db3FileReader>(std::move(*reader)));
  }
  return absl::InvalidArgumentError(absl::StrCat(
      path, ": neither an MCAP file nor a rosbag2 SQLite file (.db3)"));
}

bool IsRos2Recording(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return true;
  const std::string extension = std::filesystem::path(path).extension();
  return extension == ".mcap" || extension == ".db3";
}

absl::StatusOr<std::unique_ptr<Ros2BagSource>> Ros2BagSource::Create(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& inputs) {
  if (inputs.empty()) {
    return absl::InvalidArgumentError("ROS 2 source: no input given");
  }
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code error;
    if (std::filesystem::is_directory(input, error)) {
      absl::StatusOr<std::vector<std::string>> listed =
          Rosbag2FolderFiles(input);
      if (!listed.ok()) return listed.status();
      files.insert(files.end(), listed->begin(), listed->end());
    } else {
      files.push_back(input);
    }
  }
  for (const std::string& file : files) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) {
      return absl::NotFoundError(
          absl::StrCat(file, ": no such MCAP or rosbag2 file (ROS 2 source)"));
    }
  }
  if (!(options.source().rosbag().orientation_norm_tolerance() >= 0.)) {
    return absl::InvalidArgumentError(
        "source.rosbag.orientation_norm_tolerance must be >= 0");
  }
  auto source = std::unique_ptr<Ros2BagSource>(
      new Ros2BagSource(options, std::move(files)));
  if (source->converter_.empty()) {
    return absl::InvalidArgumentError(
        "ROS 2 source: the sensor setup names no topic (sensors.laser.topic, "
        "sensors.imu.topic, ...)");
  }
  return source;
}

Ros2BagSource::Ros2BagSource(const proto::ThermalSlamOptions& options,
                             std::vector<std::string> files)
    : options_(options), files_(std::move(files)), converter_(options) {}

absl::StatusOr<std::optional<sensor::SensorMessage>> Ros2BagSource::Convert(
    const Ros2RawMessage& raw) {
  const std::string position = absl::StrCat(
      files_[file_index_], ": message #", read_in_file_, " (topic ", raw.topic,
      ", time ", common::ToString(raw.time), ")");
  const bool multi_echo =
      WithoutMsg(raw.type) == "sensor_msgs/MultiEchoLaserScan";
  return converter_.Convert(
      raw.topic, multi_echo, [&](RosTopicConverter::MessagePointer message) {
        return std::visit(
            [&](auto* typed) { return Decode(raw, position, typed); }, message);
      });
}

absl::StatusOr<std::optional<sensor::SensorMessage>> Ros2BagSource::Next() {
  if (!error_.ok()) return error_;
  const bool ignore_unknown =
      options_.source().rosbag().ignore_unknown_topics();
  while (!finished_) {
    if (reader_ == nullptr) {
      if (file_index_ >= files_.size()) {
        finished_ = true;
        break;
      }
      absl::StatusOr<std::unique_ptr<Ros2FileReader>> reader =
          OpenRos2File(files_[file_index_]);
      if (!reader.ok()) {
        error_ = reader.status();
        return error_;
      }
      reader_ = std::move(*reader);
      read_in_file_ = 0;
    }
    absl::StatusOr<std::optional<Ros2RawMessage>> raw = reader_->Next();
    if (!raw.ok()) {
      error_ = raw.status();
      return error_;
    }
    if (!raw->has_value()) {
      reader_.reset();
      ++file_index_;
      continue;
    }
    ++read_in_file_;
    if (ignore_unknown && !converter_.Lookup((*raw)->topic)) continue;
    absl::StatusOr<std::optional<sensor::SensorMessage>> message =
        Convert(**raw);
    if (!message.ok()) {
      error_ = message.status();
      return error_;
    }
    if (message->has_value()) return message;
  }
  return std::nullopt;
}

double Ros2BagSource::Progress() const {
  if (finished_) return 1.;
  double done = static_cast<double>(file_index_);
  if (reader_ != nullptr) done += reader_->Progress();
  return std::min(1., done / files_.size());
}

void RegisterRos2BagSources() {
  for (const char* type : {"mcap", "rosbag2"}) {
    sensor::RegisterSensorSource(
        type,
        [](const proto::ThermalSlamOptions& options,
           const std::vector<std::string>& paths)
            -> absl::StatusOr<std::unique_ptr<sensor::SensorSource>> {
          absl::StatusOr<std::unique_ptr<Ros2BagSource>> source =
              Ros2BagSource::Create(options, paths);
          if (!source.ok()) return source.status();
          return std::unique_ptr<sensor::SensorSource>(std::move(*source));
        });
  }
}

}  // namespace io
}  // namespace thermal_slam
