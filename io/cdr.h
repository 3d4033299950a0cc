#ifndef THERMAL_SLAM_IO_CDR_H_
#define THERMAL_SLAM_IO_CDR_H_

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace io {

// XCDR1, the plain CDR of ROS 2 messages (rmw, rosbag2, MCAP's "cdr"): a
// 4-byte encapsulation header (00 00: big endian, 00 01: little endian), then
// the fields in order, each primitive aligned to its own size counted from the
// byte after the header; a string is a uint32 length that includes the NUL,
// then the bytes; a sequence is a uint32 count, then its elements; a fixed
// array has no count.
//
// CdrReader and CdrWriter have the same field methods (Value, String,
// Sequence, Array, Count), so one template per message type both reads and
// writes it (io/ros2_messages.cc). The reader checks every length against the
// bytes left: the first failure is kept (which field, at which payload byte,
// what was expected) and every later read fails too.
class CdrReader {
 public:
  static constexpr bool kReading = true;

  // 'data' is the whole payload, header included; it must outlive the reader.
  static absl::StatusOr<CdrReader> Create(const uint8_t* data, size_t size);

  template <typename T>
  bool Value(const char* field, T& value) {
    static_assert(std::is_arithmetic_v<T>);
    if (!Align(field, sizeof(T)) || !Need(field, sizeof(T), "a value")) {
      return false;
    }
    std::memcpy(&value, data_ + position_, sizeof(T));
    if (swap_) value = Swapped(value);
    position_ += sizeof(T);
    return true;
  }

  bool String(const char* field, std::string& value);

  // A uint32 element count; 'min_element_size' bytes per element must be left
  // (so that a damaged count cannot make us allocate).
  bool Count(const char* field, size_t min_element_size, uint32_t& count);

  // A sequence of primitives: count, then (when not empty) the elements
  // aligned to their size.
  template <typename T>
  bool Sequence(const char* field, std::vector<T>& values) {
    uint32_t count = 0;
    if (!Count(field, sizeof(T), count)) return false;
    values.resize(count);
    return count == 0 || Elements(field, values.data(), count);
  }

  // A fixed-size array of primitives (no count).
  template <typename FixedArray>
  bool Array(const char* field, FixedArray& values) {
    return Elements(field, values.data(), values.size());
  }

  // Bytes after the header read so far (where the next field starts).
  size_t position() const { return position_; }
  size_t remaining() const { return size_ - position_; }
  bool big_endian() const { return swap_; }
  // OK, or the first failure.
  const absl::Status& status() const { return status_; }
  // Fails unless everything was read; up to 7 zero bytes of end padding are
  // accepted.
  absl::Status Finish();

 private:
  CdrReader(const uint8_t* data, size_t size, bool swap)
      : data_(data), size_(size), swap_(swap) {}

  template <typename T>
  static T Swapped(T value) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (size_t i = 0; i < sizeof(T) / 2; ++i) {
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  template <typename T>
  bool Elements(const char* field, T* values, size_t count) {
    static_assert(std::is_arithmetic_v<T>);
    if (count == 0) return true;
    if (!Align(field, sizeof(T))) return false;
    if (count > remaining() / sizeof(T)) {
      return Need(field, count * sizeof(T), "the elements");
    }
    std::memcpy(values, data_ + position_, count * sizeof(T));
    if (swap_ && sizeof(T) > 1) {
      for (size_t i = 0; i < count; ++i) values[i] = Swapped(values[i]);
    }
    position_ += count * sizeof(T);
    return true;
  }

  bool Align(const char* field, size_t alignment);
  bool Need(const char* field, size_t bytes, const char* what);
  bool Fail(const char* field, const std::string& what);

  const uint8_t* data_;  // after the header
  size_t size_;          // bytes after the header
  bool swap_;            // big endian data on this little-endian host
  size_t position_ = 0;
  absl::Status status_;
};

// Writes XCDR1 with a little-endian header (or big endian, for tests).
class CdrWriter {
 public:
  static constexpr bool kReading = false;

  explicit CdrWriter(bool big_endian = false);

  template <typename T>
  bool Value(const char*, const T& value) {
    static_assert(std::is_arithmetic_v<T>);
    Align(sizeof(T));
    Append(&value, 1);
    return true;
  }
  bool String(const char* field, const std::string& value);
  bool Count(const char* field, size_t min_element_size, uint32_t count);
  template <typename T>
  bool Sequence(const char* field, const std::vector<T>& values) {
    Count(field, sizeof(T), static_cast<uint32_t>(values.size()));
    if (!values.empty()) {
      Align(sizeof(T));
      Append(values.data(), values.size());
    }
    return true;
  }
  template <typename FixedArray>
  bool Array(const char*, const FixedArray& values) {
    using T = std::decay_t<decltype(values[0])>;
    Align(sizeof(T));
    Append(values.data(), values.size());
    return true;
  }

  // The payload, header included.
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t> Release() { return std::move(bytes_); }

 private:
  void Align(size_t alignment);
  template <typename T>
  void Append(const T* values, size_t count) {
    const size_t start = bytes_.size();
    bytes_.resize(start + count * sizeof(T));
    std::memcpy(bytes_.data() + start, values, count * sizeof(T));
    if (big_endian_ && sizeof(T) > 1) {
      for (size_t i = 0; i < count; ++i) {
        uint8_t* p = bytes_.data() + start + i * sizeof(T);
        for (size_t j = 0; j < sizeof(T) / 2; ++j) {
          std::swap(p[j], p[sizeof(T) - 1 - j]);
        }
      }
    }
  }

  static constexpr size_t kHeaderSize = 4;
  bool big_endian_;
  std::vector<uint8_t> bytes_;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_CDR_H_
