#ifndef THERMAL_SLAM_IO_MCAP_RECORDS_H_
#define THERMAL_SLAM_IO_MCAP_RECORDS_H_

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace thermal_slam {
namespace io {
namespace mcap {

// The pieces of the MCAP format (https://mcap.dev/spec) shared by
// io/mcap_writer and io/mcap_reader: record op codes, the magic and
// little-endian field encoding. Each record is <op u8><length u64><content>.

constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr size_t kMagicSize = sizeof(kMagic);
// Op code and content length.
constexpr size_t kRecordPrefixSize = 9;
// A footer's content: summary_start, summary_offset_start, summary_crc.
constexpr size_t kFooterContentSize = 20;

enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0a,
  kStatistics = 0x0b,
  kMetadata = 0x0c,
  kMetadataIndex = 0x0d,
  kSummaryOffset = 0x0e,
  kDataEnd = 0x0f,
};

// Builds record content.
class Fields {
 public:
  template <typename T>
  Fields& Add(T value) {
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
    return *this;
  }
  // A uint32 length, then the bytes.
  Fields& String(const std::string& value) {
    Add(static_cast<uint32_t>(value.size()));
    return Raw(value.data(), value.size());
  }
  Fields& Raw(const void* data, size_t size) {
    const size_t at = bytes_.size();
    bytes_.resize(at + size);
    if (size > 0) std::memcpy(bytes_.data() + at, data, size);
    return *this;
  }
  // A record: op, length, content.
  std::vector<uint8_t> Record(uint8_t op) const {
    Fields record;
    record.Add(op).Add(static_cast<uint64_t>(bytes_.size()));
    record.Raw(bytes_.data(), bytes_.size());
    return record.bytes_;
  }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// Reads record content with bounds checks: a read past the end fails and
// every later one does too; 'failed_field' names the first that failed.
class FieldParser {
 public:
  FieldParser(const uint8_t* data, uint64_t size) : data_(data), size_(size) {}

  template <typename T>
  bool Read(const char* field, T* value) {
    if (!Need(field, sizeof(T))) return false;
    std::memcpy(value, data_ + position_, sizeof(T));
    position_ += sizeof(T);
    return true;
  }
  bool String(const char* field, std::string* value) {
    uint32_t length = 0;
    if (!Read(field, &length) || !Need(field, length)) return false;
    value->assign(reinterpret_cast<const char*>(data_ + position_), length);
    position_ += length;
    return true;
  }
  // A uint32 or uint64 ('Length') length-prefixed range: its start and size.
  template <typename Length>
  bool Range(const char* field, uint64_t* start, uint64_t* size) {
    Length length = 0;
    if (!Read(field, &length) || !Need(field, length)) return false;
    *start = position_;
    *size = length;
    position_ += length;
    return true;
  }
  bool Skip(const char* field, uint64_t bytes) {
    if (!Need(field, bytes)) return false;
    position_ += bytes;
    return true;
  }

  uint64_t position() const { return position_; }
  uint64_t remaining() const { return size_ - position_; }
  bool ok() const { return failed_field_ == nullptr; }
  const char* failed_field() const { return failed_field_; }

 private:
  bool Need(const char* field, uint64_t bytes) {
    if (failed_field_ != nullptr) return false;
    if (bytes > size_ - position_) {
      failed_field_ = field;
      return false;
    }
    return true;
  }

  const uint8_t* data_;
  uint64_t size_;
  uint64_t position_ = 0;
  const char* failed_field_ = nullptr;
};

}  // namespace mcap
}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_MCAP_RECORDS_H_
