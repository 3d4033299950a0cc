// State files: a sequence of protobuf messages framed for safe storage.
//
// Layout (all integers little-endian):
//
//   offset 0   8 bytes   magic number "\x89TSLAM\r\n" (the high first byte and
//                        the CR LF catch text-mode transfers, like PNG's)
//   offset 8   uint32    format version (kProtoStreamFormatVersion)
//   then, once per record:
//              uint64    compressed_size (bytes of the zlib stream that
//              follows,
//                        always < kProtoStreamEndMarker)
//              uint32    CRC-32 (zlib crc32) of those compressed bytes
//              bytes     zlib stream (RFC 1950) of one message, serialized
//                        deterministically
//   then the end marker, exactly once, as the last bytes of the file:
//              uint64    kProtoStreamEndMarker (all bits set)
//              uint64    number of records in the file
//              uint32    CRC-32 of every byte of the file before this field
//
// The end marker makes a file cut at a record boundary detectable, and its CRC
// covers the whole file (magic, version, every length and record CRC).
// Writers replace the target atomically: the bytes go to a temporary file in
// the same folder, which is fsync'ed and renamed over the target, then the
// folder is fsync'ed. The message type is the caller's contract (state files
// hold proto::StateRecord, proto/state.proto).
#ifndef THERMAL_SLAM_IO_PROTO_STREAM_H_
#define THERMAL_SLAM_IO_PROTO_STREAM_H_

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "google/protobuf/message.h"
#include "io/atomic_file.h"

namespace thermal_slam {
namespace io {

inline constexpr uint32_t kProtoStreamFormatVersion = 1;
inline constexpr char kProtoStreamMagic[8] = {'\x89', 'T', 'S',  'L',
                                              'A',    'M', '\r', '\n'};
inline constexpr uint64_t kProtoStreamEndMarker = ~uint64_t{0};

// Appends records to a temporary file in the target's folder; nothing appears
// under 'path' until Close() succeeds.
class ProtoStreamWriter {
 public:
  explicit ProtoStreamWriter(std::string path);
  ~ProtoStreamWriter();  // without a successful Close: removes any temporary
                         // file

  ProtoStreamWriter(const ProtoStreamWriter&) = delete;
  ProtoStreamWriter& operator=(const ProtoStreamWriter&) = delete;

  // Deterministic serialization, fixed zlib level: the same messages give the
  // same bytes. After a failure every later call returns the first error.
  absl::Status WriteProto(const google::protobuf::Message& message);

  // WriteProto in two steps, so that records can be encoded on several
  // threads and written in order: EncodeRecord serializes and compresses a
  // message into its record (no writer state, thread-safe);
  // WriteEncodedRecord appends it, or fails with its error.
  static absl::StatusOr<std::string> EncodeRecord(
      const google::protobuf::Message& message);
  absl::Status WriteEncodedRecord(const absl::StatusOr<std::string>& frame);

  // Writes the end marker, flushes, fsyncs, renames over 'path', fsyncs the
  // folder.
  absl::Status Close();

 private:
  absl::Status Append(const std::string& bytes);

  const std::string path_;
  std::unique_ptr<AtomicFileWriter> file_;
  absl::Status status_;
  uint64_t num_records_ = 0;
  uint32_t file_crc_ = 0;  // CRC-32 of every byte written so far
  bool closed_ = false;
};

// One record as ProtoStreamReader::ReadRecord read it: its index, where it
// starts in the file and its compressed bytes (CRC checked; 'compressed' may
// be longer than 'size', its buffer is reused).
struct ProtoStreamRecord {
  uint64_t index = 0;
  uint64_t offset = 0;
  uint64_t size = 0;
  std::string compressed;
};

class ProtoStreamReader {
 public:
  // Checks the magic number and the format version (a newer version says which
  // is supported and to upgrade thermal_slam); an empty file says so.
  static absl::StatusOr<std::unique_ptr<ProtoStreamReader>> Open(
      const std::string& path);
  ~ProtoStreamReader();

  ProtoStreamReader(const ProtoStreamReader&) = delete;
  ProtoStreamReader& operator=(const ProtoStreamReader&) = delete;

  uint32_t format_version() const { return format_version_; }

  // Reads the next record: true, or false at the end marker (and on every call
  // after it). Each record is checked on its own (CRC), but truncation and
  // reordering show only at the end marker: accept a file's content only once
  // this returned false. Errors (DataLoss / InvalidArgument) name the file, the
  // record index and the byte offset: truncated length/body, CRC mismatch, zlib
  // failure, unparsable message, missing end marker, bytes after the end
  // marker, absurd length (no huge allocation from a flipped byte).
  absl::StatusOr<bool> ReadProto(google::protobuf::Message* message);

  // ReadProto in two steps, so that records can be decoded on several
  // threads: ReadRecord reads the next record and checks its CRC (true), or
  // the end marker (false); DecodeRecord inflates and parses one record into
  // 'message', with '*scratch' as its buffer (const: safe on several threads
  // at once). Errors as ReadProto's; a DecodeRecord error does not stop
  // ReadRecord, the caller decides.
  absl::StatusOr<bool> ReadRecord(ProtoStreamRecord* record);
  absl::Status DecodeRecord(const ProtoStreamRecord& record,
                            google::protobuf::Message* message,
                            std::string* scratch) const;

 private:
  ProtoStreamReader(std::string path, std::FILE* file, uint64_t file_size);
  absl::Status ReadExactly(void* data, uint64_t size);
  absl::Status Error(const std::string& what) const;
  absl::Status RecordError(uint64_t index, uint64_t offset,
                           const std::string& what) const;

  const std::string path_;
  std::FILE* file_;
  const uint64_t file_size_;
  uint64_t offset_ = 0;         // byte offset of the next unread byte
  uint64_t num_records_ = 0;    // records read so far
  uint64_t record_offset_ = 0;  // where the record being read starts
  uint32_t file_crc_ = 0;       // CRC-32 of every byte read so far
  uint32_t format_version_ = 0;
  bool at_end_ = false;
  absl::Status status_;  // the first error; returned again on later calls
  // Reused from record to record (only grown): a fresh, zero-filled buffer
  // per record took a third of the time of reading site_floor's state.
  ProtoStreamRecord record_;
  std::string serialized_;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_PROTO_STREAM_H_
