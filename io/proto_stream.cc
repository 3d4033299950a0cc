#include "io/proto_stream.h"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <utility>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "google/protobuf/io/coded_stream.h"
#include "google/protobuf/io/zero_copy_stream_impl_lite.h"

namespace thermal_slam {
namespace io {
namespace {

// Fixed so that the same messages give the same bytes whatever zlib's default
// becomes. Level 1 (Z_BEST_SPEED): state files are mostly float arrays, which
// deflate barely shrinks at any level; on a 58 MB synthetic state level 1 wrote
// twice as fast as level 6 (31 vs 15 MB/s of CPU) for a 0.5 % smaller file.
constexpr int kZlibLevel = 1;
// The writer hands the file system at least this many bytes at a time.
constexpr size_t kWriteBufferBytes = size_t{1} << 20;
// protobuf cannot parse (or serialize) a message larger than 2 GiB - 1.
constexpr uint64_t kMaxMessageBytes = INT_MAX;
constexpr size_t kFileHeaderBytes = sizeof(kProtoStreamMagic) + 4;
constexpr size_t kRecordHeaderBytes = 8 + 4;

void PutUint32(uint32_t value, std::string* out) {
  for (int i = 0; i < 4; ++i)
    out->push_back(static_cast<char>(value >> (8 * i)));
}

void PutUint64(uint64_t value, std::string* out) {
  for (int i = 0; i < 8; ++i)
    out->push_back(static_cast<char>(value >> (8 * i)));
}

uint32_t GetUint32(const unsigned char* bytes) {
  uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | bytes[i];
  return value;
}

uint64_t GetUint64(const unsigned char* bytes) {
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = (value << 8) | bytes[i];
  return value;
}

uint32_t Crc32(uint32_t crc, const void* data, size_t size) {
  return static_cast<uint32_t>(
      crc32_z(crc, static_cast<const Bytef*>(data), size));
}

std::string Hex(const unsigned char* bytes, size_t size) {
  return absl::BytesToHexString(
      absl::string_view(reinterpret_cast<const char*>(bytes), size));
}

}  // namespace

// ---------------------------------------------------------------- writer

ProtoStreamWriter::ProtoStreamWriter(std::string path)
    : path_(std::move(path)) {
  absl::StatusOr<std::unique_ptr<AtomicFileWriter>> file =
      AtomicFileWriter::Create(path_);
  if (!file.ok()) {
    status_ = file.status();
    return;
  }
  file_ = std::move(*file);
  std::string header(kProtoStreamMagic, sizeof(kProtoStreamMagic));
  PutUint32(kProtoStreamFormatVersion, &header);
  status_ = Append(header);
}

ProtoStreamWriter::~ProtoStreamWriter() = default;  // file_ removes its file

absl::Status ProtoStreamWriter::Append(const std::string& bytes) {
  file_crc_ = Crc32(file_crc_, bytes.data(), bytes.size());
  absl::Status status = file_->Append(bytes.data(), bytes.size());
  if (!status.ok()) file_.reset();
  return status;
}

absl::StatusOr<std::string> ProtoStreamWriter::EncodeRecord(
    const google::protobuf::Message& message) {
  const size_t message_size = message.ByteSizeLong();
  if (message_size > kMaxMessageBytes) {
    return absl::InvalidArgumentError(
        absl::StrCat(message.GetTypeName(), " of ", message_size,
                     " bytes, more than protobuf's ", kMaxMessageBytes));
  }
  std::string serialized;
  {
    google::protobuf::io::StringOutputStream string_stream(&serialized);
    google::protobuf::io::CodedOutputStream coded(&string_stream);
    coded.SetSerializationDeterministic(true);
    message.SerializeWithCachedSizes(&coded);
    if (coded.HadError()) {
      return absl::InternalError(
          absl::StrCat("cannot serialize ", message.GetTypeName()));
    }
  }
  uLongf compressed_size = compressBound(serialized.size());
  std::string frame;
  frame.resize(kRecordHeaderBytes + compressed_size);
  Bytef* body = reinterpret_cast<Bytef*>(&frame[kRecordHeaderBytes]);
  const int result = compress2(
      body, &compressed_size, reinterpret_cast<const Bytef*>(serialized.data()),
      serialized.size(), kZlibLevel);
  if (result != Z_OK) {
    return absl::InternalError(absl::StrCat(
        "cannot compress ", message.GetTypeName(), ": zlib error ", result));
  }
  frame.resize(kRecordHeaderBytes + compressed_size);
  std::string record_header;
  PutUint64(compressed_size, &record_header);
  PutUint32(Crc32(0, body, compressed_size), &record_header);
  std::memcpy(&frame[0], record_header.data(), kRecordHeaderBytes);
  return frame;
}

absl::Status ProtoStreamWriter::WriteEncodedRecord(
    const absl::StatusOr<std::string>& frame) {
  if (closed_) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot write a record to ", path_, ": already closed"));
  }
  if (!status_.ok()) return status_;
  if (!frame.ok()) {
    status_ =
        absl::Status(frame.status().code(),
                     absl::StrCat("cannot write record ", num_records_, " to ",
                                  path_, ": ", frame.status().message()));
    file_.reset();
    return status_;
  }
  status_ = Append(*frame);
  if (status_.ok()) ++num_records_;
  return status_;
}

absl::Status ProtoStreamWriter::WriteProto(
    const google::protobuf::Message& message) {
  if (closed_ || !status_.ok()) return WriteEncodedRecord(std::string());
  return WriteEncodedRecord(EncodeRecord(message));
}

absl::Status ProtoStreamWriter::Close() {
  if (closed_) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot close ", path_, ": already closed"));
  }
  closed_ = true;
  if (!status_.ok()) return status_;
  std::string marker;
  PutUint64(kProtoStreamEndMarker, &marker);
  PutUint64(num_records_, &marker);
  file_crc_ = Crc32(file_crc_, marker.data(), marker.size());
  PutUint32(file_crc_, &marker);
  status_ = file_->Append(marker.data(), marker.size());
  if (status_.ok()) status_ = file_->Commit();
  file_.reset();
  return status_;
}

// ---------------------------------------------------------------- reader

absl::StatusOr<std::unique_ptr<ProtoStreamReader>> ProtoStreamReader::Open(
    const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    const std::string reason = std::strerror(errno);
    const std::string message =
        absl::StrCat("cannot open state file ", path, ": ", reason);
    return errno == ENOENT ? absl::NotFoundError(message)
                           : absl::InvalidArgumentError(message);
  }
  struct stat info;
  if (::fstat(fileno(file), &info) != 0 || !S_ISREG(info.st_mode)) {
    std::fclose(file);
    return absl::InvalidArgumentError(
        absl::StrCat("cannot read state file ", path, ": not a regular file"));
  }
  std::unique_ptr<ProtoStreamReader> reader(
      new ProtoStreamReader(path, file, static_cast<uint64_t>(info.st_size)));
  if (reader->file_size_ == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, " is empty (0 bytes): not a thermal_slam state file"));
  }
  unsigned char magic[sizeof(kProtoStreamMagic)];
  const size_t magic_bytes =
      std::min<uint64_t>(sizeof(magic), reader->file_size_);
  if (absl::Status status = reader->ReadExactly(magic, magic_bytes);
      !status.ok()) {
    return status;
  }
  if (std::memcmp(magic, kProtoStreamMagic, magic_bytes) != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, " is not a thermal_slam state file: wrong magic number (bytes 0-",
        magic_bytes - 1, " are ", Hex(magic, magic_bytes), ", expected ",
        Hex(reinterpret_cast<const unsigned char*>(kProtoStreamMagic),
            sizeof(kProtoStreamMagic)),
        ")"));
  }
  if (reader->file_size_ < kFileHeaderBytes) {
    return absl::DataLossError(
        absl::StrCat(path, " is truncated: ", reader->file_size_,
                     " bytes, shorter than the ", kFileHeaderBytes,
                     "-byte file header (magic number and format version)"));
  }
  unsigned char version[4];
  if (absl::Status status = reader->ReadExactly(version, sizeof(version));
      !status.ok()) {
    return status;
  }
  reader->format_version_ = GetUint32(version);
  if (reader->format_version_ == 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": invalid state file format version 0 at byte ",
                     sizeof(kProtoStreamMagic), " (the file is damaged)"));
  }
  if (reader->format_version_ > kProtoStreamFormatVersion) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, " has state file format version ", reader->format_version_,
        ", newer than this thermal_slam supports (format version ",
        kProtoStreamFormatVersion, "): upgrade thermal_slam to read it"));
  }
  return reader;
}

ProtoStreamReader::ProtoStreamReader(std::string path, std::FILE* file,
                                     uint64_t file_size)
    : path_(std::move(path)), file_(file), file_size_(file_size) {}

ProtoStreamReader::~ProtoStreamReader() { std::fclose(file_); }

absl::Status ProtoStreamReader::Error(const std::string& what) const {
  return RecordError(num_records_, record_offset_, what);
}

absl::Status ProtoStreamReader::RecordError(const uint64_t index,
                                            const uint64_t offset,
                                            const std::string& what) const {
  return absl::DataLossError(
      absl::StrCat(path_, ": record ", index, " at byte ", offset, ": ", what));
}

absl::Status ProtoStreamReader::ReadExactly(void* data, uint64_t size) {
  if (size > file_size_ - offset_) {
    return absl::DataLossError(absl::StrCat(path_, ": truncated at byte ",
                                            file_size_, " (wanted ", size,
                                            " bytes at byte ", offset_, ")"));
  }
  if (size > 0 && std::fread(data, 1, size, file_) != size) {
    return absl::DataLossError(absl::StrCat(path_, ": cannot read ", size,
                                            " bytes at byte ", offset_, ": ",
                                            std::strerror(errno)));
  }
  file_crc_ = Crc32(file_crc_, data, size);
  offset_ += size;
  return absl::OkStatus();
}

absl::StatusOr<bool> ProtoStreamReader::ReadRecord(
    ProtoStreamRecord* const record) {
  if (!status_.ok()) return status_;
  if (at_end_) return false;
  status_ = [&]() -> absl::Status {
    record_offset_ = offset_;
    const uint64_t remaining = file_size_ - offset_;
    if (remaining == 0) {
      return Error(
          "the file ends without the end marker (truncated after a complete "
          "record)");
    }
    if (remaining < 8) {
      return Error(absl::StrCat("truncated inside the record length (",
                                remaining, " of 8 bytes)"));
    }
    unsigned char length[8];
    if (absl::Status status = ReadExactly(length, sizeof(length));
        !status.ok()) {
      return status;
    }
    const uint64_t size = GetUint64(length);
    if (size == kProtoStreamEndMarker) {
      unsigned char count[8];
      unsigned char crc[4];
      if (file_size_ - offset_ < sizeof(count) + sizeof(crc)) {
        return Error(absl::StrCat("truncated inside the end marker (",
                                  file_size_ - record_offset_,
                                  " of 20 bytes)"));
      }
      if (absl::Status status = ReadExactly(count, sizeof(count));
          !status.ok()) {
        return status;
      }
      const uint32_t computed = file_crc_;
      if (absl::Status status = ReadExactly(crc, sizeof(crc)); !status.ok()) {
        return status;
      }
      if (GetUint32(crc) != computed) {
        return Error(absl::StrFormat(
            "end marker: file CRC-32 mismatch (stored %08x, computed %08x): "
            "the file is damaged",
            GetUint32(crc), computed));
      }
      if (GetUint64(count) != num_records_) {
        return Error(absl::StrCat("end marker says ", GetUint64(count),
                                  " records, the file holds ", num_records_));
      }
      if (offset_ != file_size_) {
        return Error(absl::StrCat(file_size_ - offset_,
                                  " unexpected bytes after the end marker"));
      }
      at_end_ = true;
      return absl::OkStatus();
    }
    if (remaining < kRecordHeaderBytes) {
      return Error(absl::StrCat("truncated inside the record header (",
                                remaining, " of ", kRecordHeaderBytes,
                                " bytes)"));
    }
    // Checked before allocating: a flipped length byte must not allocate more
    // than the file holds.
    if (size > remaining - kRecordHeaderBytes) {
      return Error(
          absl::StrCat("record length ", size, " bytes exceeds the ",
                       remaining - kRecordHeaderBytes,
                       " bytes left in the file (truncated or damaged)"));
    }
    unsigned char crc_bytes[4];
    if (absl::Status status = ReadExactly(crc_bytes, sizeof(crc_bytes));
        !status.ok()) {
      return status;
    }
    std::string& compressed = record->compressed;
    if (compressed.size() < size) compressed.resize(size);
    if (absl::Status status = ReadExactly(compressed.data(), size);
        !status.ok()) {
      return status;
    }
    const uint32_t stored_crc = GetUint32(crc_bytes);
    const uint32_t computed_crc = Crc32(0, compressed.data(), size);
    if (stored_crc != computed_crc) {
      return Error(absl::StrFormat(
          "CRC-32 mismatch (stored %08x, computed %08x over %d bytes): the "
          "record is damaged",
          stored_crc, computed_crc, size));
    }
    record->index = num_records_;
    record->offset = record_offset_;
    record->size = size;
    ++num_records_;
    return absl::OkStatus();
  }();
  if (!status_.ok()) return status_;
  return !at_end_;
}

absl::Status ProtoStreamReader::DecodeRecord(
    const ProtoStreamRecord& record, google::protobuf::Message* const message,
    std::string* const scratch) const {
  const auto error = [this, &record](const std::string& what) {
    return RecordError(record.index, record.offset, what);
  };
  const uint64_t size = record.size;
  // Inflate with a growing buffer, capped at what protobuf can parse.
  std::string& serialized = *scratch;
  z_stream stream;
  std::memset(&stream, 0, sizeof(stream));
  if (inflateInit(&stream) != Z_OK) return error("cannot initialise zlib");
  // zlib only reads next_in (its type is not const without ZLIB_CONST).
  stream.next_in =
      reinterpret_cast<Bytef*>(const_cast<char*>(record.compressed.data()));
  stream.avail_in = 0;
  uint64_t input_left = size;
  int result = Z_OK;
  const uint64_t first_guess =
      std::min<uint64_t>(std::max<uint64_t>(4 * size, 256), kMaxMessageBytes);
  if (serialized.size() < first_guess) serialized.resize(first_guess);
  size_t produced = 0;
  while (result != Z_STREAM_END) {
    if (stream.avail_in == 0 && input_left > 0) {
      stream.avail_in =
          static_cast<uInt>(std::min<uint64_t>(input_left, UINT_MAX));
      input_left -= stream.avail_in;
    }
    if (produced == serialized.size()) {
      if (serialized.size() >= kMaxMessageBytes) {
        inflateEnd(&stream);
        return error(absl::StrCat("decompresses to more than ",
                                  kMaxMessageBytes, " bytes"));
      }
      serialized.resize(
          std::min<uint64_t>(2 * serialized.size(), kMaxMessageBytes));
    }
    const size_t room =
        std::min<size_t>(serialized.size() - produced, UINT_MAX);
    stream.next_out = reinterpret_cast<Bytef*>(&serialized[produced]);
    stream.avail_out = static_cast<uInt>(room);
    result = inflate(&stream, Z_NO_FLUSH);
    produced += room - stream.avail_out;
    if (result == Z_STREAM_END) break;
    if (result == Z_BUF_ERROR && stream.avail_in == 0 && input_left == 0) {
      inflateEnd(&stream);
      return error("zlib stream ends early");
    }
    if (result != Z_OK && result != Z_BUF_ERROR) {
      const std::string reason = stream.msg != nullptr ? stream.msg : "";
      inflateEnd(&stream);
      return error(absl::StrCat("zlib error ", result, " (", reason, ")"));
    }
  }
  const bool trailing = stream.avail_in != 0 || input_left != 0;
  inflateEnd(&stream);
  if (trailing) return error("bytes after the end of the zlib stream");
  // produced <= kMaxMessageBytes (INT_MAX), the cap above.
  if (!message->ParseFromArray(serialized.data(), static_cast<int>(produced))) {
    return error(absl::StrCat("cannot parse ", produced, " bytes as ",
                              message->GetTypeName()));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> ProtoStreamReader::ReadProto(
    google::protobuf::Message* const message) {
  absl::StatusOr<bool> read = ReadRecord(&record_);
  if (!read.ok() || !*read) return read;
  status_ = DecodeRecord(record_, message, &serialized_);
  if (!status_.ok()) return status_;
  return true;
}

}  // namespace io
}  // namespace thermal_slam
