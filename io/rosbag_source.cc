#include "io/rosbag_source.h"

#include <cstring>
#include <filesystem>
#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "io/rosbag_message_conversion.h"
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

// Walks the length fields of a serialized ROS message. ROS's deserializer
// resizes a vector to the length it reads before it checks that the bytes are
// there, so one damaged length asks for gigabytes (8 GB and 27 s for a
// LaserScan's ranges): the lengths are checked against the bytes first.
class LengthWalker {
 public:
  explicit LengthWalker(const std::vector<uint8_t>& bytes)
      : data_(bytes.data()), left_(bytes.size()) {}

  bool Skip(uint64_t n) {
    if (n > left_) return false;
    data_ += n;
    left_ -= n;
    return true;
  }
  // A length field, for elements of at least 'element_size' bytes.
  bool Length(uint64_t element_size, uint32_t* n) {
    if (left_ < 4) return false;
    std::memcpy(n, data_, 4);
    return Skip(4) && *n <= left_ / element_size;
  }
  bool Array(uint64_t element_size) {
    uint32_t n;
    return Length(element_size, &n) && Skip(n * element_size);
  }
  bool String() { return Array(1); }
  bool Header() { return Skip(4 + 8) && String(); }
  // A LaserEcho[] (each a float32[]).
  bool Echoes() {
    uint32_t n;
    if (!Length(4, &n)) return false;
    for (uint32_t i = 0; i < n; ++i) {
      if (!Array(4)) return false;
    }
    return true;
  }

 private:
  const uint8_t* data_;
  uint64_t left_;
};

// Whether the vector lengths in 'bytes' fit them (types without vectors:
// true; strings are checked before they are allocated).
template <typename T>
bool LengthsFit(const std::vector<uint8_t>&) {
  return true;
}
template <>
bool LengthsFit<sensor_msgs::LaserScan>(const std::vector<uint8_t>& bytes) {
  LengthWalker walk(bytes);
  return walk.Header() && walk.Skip(7 * 4) && walk.Array(4) && walk.Array(4);
}
template <>
bool LengthsFit<sensor_msgs::MultiEchoLaserScan>(
    const std::vector<uint8_t>& bytes) {
  LengthWalker walk(bytes);
  return walk.Header() && walk.Skip(7 * 4) && walk.Echoes() && walk.Echoes();
}
template <>
bool LengthsFit<sensor_msgs::Image>(const std::vector<uint8_t>& bytes) {
  LengthWalker walk(bytes);
  // height, width, encoding, is_bigendian, step, data.
  return walk.Header() && walk.Skip(8) && walk.String() && walk.Skip(1 + 4) &&
         walk.Array(1);
}
template <>
bool LengthsFit<sensor_msgs::CameraInfo>(const std::vector<uint8_t>& bytes) {
  LengthWalker walk(bytes);
  // height, width, distortion_model, D; K, R, P, binning and roi are fixed.
  return walk.Header() && walk.Skip(8) && walk.String() && walk.Array(8);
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
  if (!LengthsFit<T>(raw.bytes)) {
    return absl::DataLossError(
        absl::StrCat(position, ": damaged message: ", raw.datatype,
                     " does not decode (a length field asks for more than its ",
                     raw.bytes.size(), " bytes)"));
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

// "2 damaged parts skipped (B bytes, M messages lost), every other message
// read; the first: FILE: byte P (S bytes, N messages lost): REASON (and K
// more)".
absl::Status DamagedInputError(const std::vector<sensor::DamagedPart>& parts) {
  const sensor::DamageTotals totals = sensor::TotalDamage(parts);
  const sensor::DamagedPart& first = parts.front();
  return absl::DataLossError(absl::StrCat(
      "damaged input: ", parts.size(), " damaged part",
      parts.size() == 1 ? "" : "s", " skipped (", totals.bytes, " bytes, ",
      totals.messages_lost, totals.some_unknown ? "+" : "",
      " messages lost), every other message read; the ", "first: ", first.path,
      ": ",
      first.position >= 0 ? absl::StrCat("byte ", first.position, " (") : "(",
      first.size, " bytes, ",
      first.messages_lost >= 0 ? absl::StrCat(first.messages_lost)
                               : std::string("unknown"),
      " messages lost): ", first.reason,
      parts.size() > 1 ? absl::StrCat(" (and ", parts.size() - 1, " more)")
                       : std::string()));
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
        // Damage ends the input with an error, after everything else.
        if (!converter_.report().damaged_parts.empty()) {
          error_ = DamagedInputError(converter_.report().damaged_parts);
          return error_;
        }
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
      for (const BagDamage& damage : reader_->damage()) {
        converter_.mutable_report()->damaged_parts.push_back(
            {bag_paths_[bag_index_], static_cast<int64_t>(damage.position),
             static_cast<int64_t>(damage.size), damage.messages_lost,
             damage.reason});
      }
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
      // A message that does not decode is lost alone.
      const std::string& path = bag_paths_[bag_index_];
      converter_.mutable_report()->damaged_parts.push_back(
          {path, -1, static_cast<int64_t>((*raw)->bytes.size()), 1,
           std::string(
               absl::StripPrefix(message.status().message(), path + ": "))});
      continue;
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
