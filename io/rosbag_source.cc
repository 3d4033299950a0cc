#include "io/rosbag_source.h"

#include <filesystem>
#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"
#include "ros/serialization.h"

namespace thermal_slam {
namespace io {
namespace {

// The position of a message in errors: file, number, topic and bag time.
std::string Position(const std::string& path, int64_t index,
                     const RawBagMessage& raw) {
  return absl::StrCat(path, ": message #", index, " (topic ", raw.topic,
                      ", bag time ", common::ToString(raw.bag_time), ")");
}

// Deserializes 'raw' into 'message'. A type mismatch is a rejection
// (InvalidArgument with the reason); bytes that do not decode are damage.
template <typename T>
absl::Status Decode(const RawBagMessage& raw, const std::string& position,
                    T* message) {
  const std::string md5 = ros::message_traits::md5sum<T>();
  if (raw.datatype != ros::message_traits::datatype<T>() ||
      (raw.md5sum != md5 && raw.md5sum != "*")) {
    return absl::InvalidArgumentError(
        absl::StrCat("type ", raw.datatype, " (md5 ", raw.md5sum, ") is not ",
                     ros::message_traits::datatype<T>()));
  }
  try {
    ros::serialization::IStream stream(const_cast<uint8_t*>(raw.bytes.data()),
                                       static_cast<uint32_t>(raw.bytes.size()));
    ros::serialization::deserialize(stream, *message);
    if (stream.getLength() != 0) {
      return absl::DataLossError(absl::StrCat(
          position, ": damaged message: ", stream.getLength(), " of its ",
          raw.bytes.size(), " bytes are left after decoding a ", raw.datatype));
    }
  } catch (const std::exception& e) {
    return absl::DataLossError(
        absl::StrCat(position, ": damaged message: ", raw.datatype,
                     " does not decode (", e.what(), ")"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<RosbagSource>> RosbagSource::Create(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& bag_paths) {
  if (bag_paths.empty()) {
    return absl::InvalidArgumentError("rosbag source: no bag file given");
  }
  for (const std::string& path : bag_paths) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
      return absl::NotFoundError(
          absl::StrCat(path, ": no such bag file (rosbag source)"));
    }
  }
  if (!(options.source().rosbag().orientation_norm_tolerance() >= 0.)) {
    return absl::InvalidArgumentError(
        "source.rosbag.orientation_norm_tolerance must be >= 0");
  }
  auto source =
      std::unique_ptr<RosbagSource>(new RosbagSource(options, bag_paths));
  if (source->converter_.empty()) {
    return absl::InvalidArgumentError(
        "rosbag source: the sensor setup names no topic (sensors.laser.topic, "
        "sensors.imu.topic, ...)");
  }
  return source;
}

RosbagSource::RosbagSource(const proto::ThermalSlamOptions& options,
                           std::vector<std::string> bag_paths)
    : options_(options),
      bag_paths_(std::move(bag_paths)),
      converter_(options) {}

absl::StatusOr<std::optional<sensor::SensorMessage>> RosbagSource::Convert(
    const RawBagMessage& raw) {
  const std::string position =
      Position(bag_paths_[bag_index_], read_in_bag_, raw);
  const bool multi_echo =
      raw.datatype ==
      ros::message_traits::datatype<sensor_msgs::MultiEchoLaserScan>();
  return converter_.Convert(
      raw.topic, multi_echo, [&](RosTopicConverter::MessagePointer message) {
        return std::visit(
            [&](auto* typed) { return Decode(raw, position, typed); }, message);
      });
}

absl::StatusOr<std::optional<sensor::SensorMessage>> RosbagSource::Next() {
  if (!error_.ok()) return error_;
  while (!finished_) {
    if (reader_ == nullptr) {
      if (bag_index_ >= bag_paths_.size()) {
        finished_ = true;
        break;
      }
      const bool ignore_unknown =
          options_.source().rosbag().ignore_unknown_topics();
      const TopicFilter filter = [this,
                                  ignore_unknown](const std::string& topic) {
        return !ignore_unknown || converter_.Lookup(topic).has_value();
      };
      absl::StatusOr<std::unique_ptr<BagMessageReader>> reader =
          OpenBagMessageReader(bag_paths_[bag_index_], filter);
      if (!reader.ok()) {
        error_ = reader.status();
        return error_;
      }
      reader_ = std::move(*reader);
      read_in_bag_ = 0;
    }
    absl::StatusOr<std::optional<RawBagMessage>> raw = reader_->Next();
    if (!raw.ok()) {
      error_ = raw.status();
      return error_;
    }
    if (!raw->has_value()) {
      reader_.reset();
      ++bag_index_;
      continue;
    }
    ++read_in_bag_;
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

double RosbagSource::Progress() const {
  if (finished_) return 1.;
  double bags_done = static_cast<double>(bag_index_);
  if (reader_ != nullptr && reader_->total_messages() > 0) {
    bags_done += std::min(
        1., static_cast<double>(read_in_bag_) / reader_->total_messages());
  }
  return bags_done / bag_paths_.size();
}

void RegisterRosbagSource() {
  sensor::RegisterSensorSource(
      "rosbag",
      [](const proto::ThermalSlamOptions& options,
         const std::vector<std::string>& paths)
          -> absl::StatusOr<std::unique_ptr<sensor::SensorSource>> {
        absl::StatusOr<std::unique_ptr<RosbagSource>> source =
            RosbagSource::Create(options, paths);
        if (!source.ok()) return source.status();
        return std::unique_ptr<sensor::SensorSource>(std::move(*source));
      });
}

}  // namespace io
}  // namespace thermal_slam
