#include "io/cdr.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr size_t kHeaderSize = 4;

}  // namespace

absl::StatusOr<CdrReader> CdrReader::Create(const uint8_t* data, size_t size) {
  if (size < kHeaderSize) {
    return absl::DataLossError(
        absl::StrCat("CDR payload of ", size,
                     " bytes: expected at least the 4-byte encapsulation "
                     "header"));
  }
  // Byte 1 is the representation: 0 CDR_BE, 1 CDR_LE (byte 0 is 0 for
  // XCDR1; bytes 2-3 are options, ignored).
  if (data[0] != 0 || data[1] > 1) {
    return absl::DataLossError(absl::StrCat(
        "CDR encapsulation header ", int{data[0]}, " ", int{data[1]},
        ": expected 00 00 (big endian) or 00 01 (little endian)"));
  }
  const bool big_endian = data[1] == 0;
  return CdrReader(data + kHeaderSize, size - kHeaderSize, big_endian);
}

bool CdrReader::Fail(const char* field, const std::string& what) {
  if (status_.ok()) {
    status_ = absl::DataLossError(
        absl::StrCat("CDR field '", field, "' at payload byte ",
                     position_ + kHeaderSize, ": ", what));
  }
  return false;
}

bool CdrReader::Align(const char* field, size_t alignment) {
  if (!status_.ok()) return false;
  const size_t padding = (alignment - position_ % alignment) % alignment;
  if (padding > remaining()) {
    return Fail(field,
                absl::StrCat("expected ", padding, " bytes of alignment, ",
                             remaining(), " left"));
  }
  position_ += padding;
  return true;
}

bool CdrReader::Need(const char* field, size_t bytes, const char* what) {
  if (!status_.ok()) return false;
  if (bytes > remaining()) {
    return Fail(field, absl::StrCat("expected ", bytes, " bytes of ", what,
                                    ", ", remaining(), " left"));
  }
  return true;
}

bool CdrReader::String(const char* field, std::string& value) {
  uint32_t length = 0;
  if (!Value(field, length)) return false;
  if (length > remaining()) {
    return Fail(field, absl::StrCat("string length ", length, " but only ",
                                    remaining(), " bytes left"));
  }
  // Some writers give an empty string length 0 instead of 1 ("\0").
  if (length == 0) {
    value.clear();
    return true;
  }
  if (data_[position_ + length - 1] != 0) {
    return Fail(field, absl::StrCat("string of length ", length,
                                    " does not end with a NUL"));
  }
  value.assign(reinterpret_cast<const char*>(data_ + position_), length - 1);
  position_ += length;
  return true;
}

bool CdrReader::Count(const char* field, size_t min_element_size,
                      uint32_t& count) {
  if (!Value(field, count)) return false;
  if (min_element_size > 0 && count > remaining() / min_element_size) {
    return Fail(field, absl::StrCat("sequence of ", count, " elements (",
                                    min_element_size, "+ bytes each) but only ",
                                    remaining(), " bytes left"));
  }
  return true;
}

absl::Status CdrReader::Finish() {
  if (!status_.ok()) return status_;
  if (remaining() >= 8) {
    return absl::DataLossError(
        absl::StrCat("CDR payload: ", remaining(),
                     " bytes left after the last field (at payload byte ",
                     position_ + kHeaderSize, ")"));
  }
  for (size_t i = position_; i < size_; ++i) {
    if (data_[i] != 0) {
      return absl::DataLossError(absl::StrCat(
          "CDR payload: non-zero byte ", i + kHeaderSize,
          " after the last field (only zero padding may follow it)"));
    }
  }
  return absl::OkStatus();
}

CdrWriter::CdrWriter(bool big_endian) : big_endian_(big_endian) {
  bytes_ = {0, static_cast<uint8_t>(big_endian ? 0 : 1), 0, 0};
}

void CdrWriter::Align(size_t alignment) {
  const size_t position = bytes_.size() - kHeaderSize;
  const size_t padding = (alignment - position % alignment) % alignment;
  bytes_.resize(bytes_.size() + padding, 0);
}

bool CdrWriter::String(const char* field, const std::string& value) {
  Value(field, static_cast<uint32_t>(value.size() + 1));
  const size_t start = bytes_.size();
  bytes_.resize(start + value.size() + 1, 0);
  std::memcpy(bytes_.data() + start, value.data(), value.size());
  return true;
}

bool CdrWriter::Count(const char* field, size_t, uint32_t count) {
  return Value(field, count);
}

}  // namespace io
}  // namespace thermal_slam
