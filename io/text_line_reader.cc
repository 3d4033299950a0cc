#include "io/text_line_reader.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace io {
namespace {

// Small enough that a flipped byte loses little decoded text before it (zlib
// drops its current output batch on a data error), large enough to be fast.
constexpr unsigned kReadChunkBytes = 1u << 16;

gzFile AsGzFile(void* file) { return static_cast<gzFile>(file); }

absl::Status ErrnoStatus(const int error_number, const std::string& what) {
  const std::string message =
      absl::StrCat(what, ": ", std::strerror(error_number));
  switch (error_number) {
    case ENOENT:
      return absl::NotFoundError(message);
    case EACCES:
      return absl::PermissionDeniedError(message);
    default:
      return absl::DataLossError(message);
  }
}

}  // namespace

absl::StatusOr<std::unique_ptr<TextLineReader>> TextLineReader::Open(
    const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot read '", path, "': it is a directory"));
  }
  errno = 0;
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) {
    return ErrnoStatus(errno != 0 ? errno : ENOMEM,
                       absl::StrCat("cannot open '", path, "'"));
  }
  gzbuffer(file, kReadChunkBytes);
  const auto size = std::filesystem::file_size(path, error);
  return std::unique_ptr<TextLineReader>(new TextLineReader(
      path, file, error ? int64_t{0} : static_cast<int64_t>(size)));
}

TextLineReader::TextLineReader(std::string path, void* file,
                               const int64_t file_size)
    : path_(std::move(path)), file_(file), file_size_(file_size) {
  buffer_.resize(kReadChunkBytes);
}

TextLineReader::~TextLineReader() { gzclose(AsGzFile(file_)); }

int64_t TextLineReader::file_offset() const {
  const z_off_t offset = gzoffset(AsGzFile(file_));
  return offset < 0 ? 0 : static_cast<int64_t>(offset);
}

bool TextLineReader::compressed() const {
  return gzdirect(AsGzFile(file_)) == 0;
}

absl::Status TextLineReader::DamagedError() const {
  return absl::DataLossError(
      absl::StrCat("'", path_, "' is damaged after line ", line_number_, " (",
                   pending_reason_, "); the lines before it were read"));
}

absl::StatusOr<bool> TextLineReader::Fill() {
  // zlib hands out the data before a truncation and reports the error with the
  // next read: deliver those lines first.
  if (!pending_reason_.empty()) return DamagedError();
  if (at_end_) return false;
  // Keep the unfinished line at the front of the buffer.
  const size_t kept = buffer_end_ - buffer_begin_;
  if (buffer_begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + buffer_begin_, kept);
    buffer_begin_ = 0;
    buffer_end_ = kept;
  }
  if (buffer_.size() - buffer_end_ < kReadChunkBytes) {
    buffer_.resize(buffer_end_ + kReadChunkBytes);
  }
  errno = 0;
  const int read =
      gzread(AsGzFile(file_), buffer_.data() + buffer_end_, kReadChunkBytes);
  int zlib_error = Z_OK;
  const char* zlib_message = gzerror(AsGzFile(file_), &zlib_error);
  if (read < 0 || (zlib_error != Z_OK && zlib_error != Z_STREAM_END)) {
    std::string reason =
        zlib_error == Z_ERRNO ? std::strerror(errno) : zlib_message;
    // zlib starts its messages with the path, which our message names already.
    const std::string prefix = path_ + ": ";
    if (reason.compare(0, prefix.size(), prefix) == 0) {
      reason.erase(0, prefix.size());
    }
    pending_reason_ = absl::StrCat(compressed() ? "gzip: " : "", reason);
    if (pending_reason_.empty()) pending_reason_ = "read error";
  }
  if (read <= 0) {
    if (!pending_reason_.empty()) return DamagedError();
    at_end_ = true;
    return false;
  }
  buffer_end_ += static_cast<size_t>(read);
  return true;
}

absl::StatusOr<bool> TextLineReader::ReadLine(std::string* line) {
  if (!error_.ok()) return error_;
  size_t searched = buffer_begin_;
  while (true) {
    const void* newline =
        std::memchr(buffer_.data() + searched, '\n', buffer_end_ - searched);
    if (newline != nullptr) {
      const size_t end = static_cast<const char*>(newline) - buffer_.data();
      size_t line_end = end;
      if (line_end > buffer_begin_ && buffer_[line_end - 1] == '\r') {
        --line_end;
      }
      line->assign(buffer_.data() + buffer_begin_, line_end - buffer_begin_);
      buffer_begin_ = end + 1;
      ++line_number_;
      return true;
    }
    if (static_cast<int64_t>(buffer_end_ - buffer_begin_) > kMaxLineBytes) {
      error_ = absl::InvalidArgumentError(absl::StrCat(
          "'", path_, "': line ", line_number_ + 1, " is longer than ",
          kMaxLineBytes, " bytes; this is not a text log"));
      return error_;
    }
    const size_t unfinished = buffer_end_ - buffer_begin_;
    const absl::StatusOr<bool> filled = Fill();
    if (!filled.ok()) {
      error_ = filled.status();
      return error_;
    }
    searched = buffer_begin_ + unfinished;
    if (!*filled) {
      if (buffer_end_ == buffer_begin_) return false;
      // The last line has no '\n'.
      line->assign(buffer_.data() + buffer_begin_, buffer_end_ - buffer_begin_);
      buffer_begin_ = buffer_end_;
      ++line_number_;
      return true;
    }
  }
}

}  // namespace io
}  // namespace thermal_slam
