#ifndef THERMAL_SLAM_IO_TEXT_LINE_READER_H_
#define THERMAL_SLAM_IO_TEXT_LINE_READER_H_

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// Reads a text file line by line, gzip-compressed or not (zlib detects which).
// Lines may hold any bytes (NUL included); '\n' ends a line and a '\r' before
// it is removed. A damaged gzip stream (truncated, flipped bytes) is an error
// that names the file and the last complete line; the partial line before the
// damage is not returned.
class TextLineReader {
 public:
  // Lines longer than this are taken as a sign of a binary file.
  static constexpr int64_t kMaxLineBytes = int64_t{16} << 20;

  // NotFound / PermissionDenied / ... naming 'path' if it cannot be opened.
  static absl::StatusOr<std::unique_ptr<TextLineReader>> Open(
      const std::string& path);
  ~TextLineReader();

  TextLineReader(const TextLineReader&) = delete;
  TextLineReader& operator=(const TextLineReader&) = delete;

  // Sets 'line' to the next line and returns true; false at the end of the
  // file. After an error, every later call returns the same error.
  absl::StatusOr<bool> ReadLine(std::string* line);

  // The number of the line ReadLine() returned last (1-based; 0 before any).
  int64_t line_number() const { return line_number_; }
  // Bytes of the file (compressed bytes for .gz) consumed so far, and the size
  // of the file.
  int64_t file_offset() const;
  int64_t file_size() const { return file_size_; }
  bool compressed() const;
  const std::string& path() const { return path_; }

 private:
  TextLineReader(std::string path, void* file, int64_t file_size);
  // Refills buffer_; false at the end of the data, error on damage.
  absl::StatusOr<bool> Fill();
  absl::Status DamagedError() const;

  const std::string path_;
  void* const file_;  // a gzFile (kept opaque so users need not include zlib.h)
  const int64_t file_size_;
  std::string buffer_;
  size_t buffer_begin_ = 0;
  size_t buffer_end_ = 0;
  bool at_end_ = false;
  int64_t line_number_ = 0;
  absl::Status error_;          // returned by every call once set
  std::string pending_reason_;  // damage seen by zlib, after the data it gave
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_TEXT_LINE_READER_H_
