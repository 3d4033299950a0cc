#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace io {
namespace {

absl::Status ErrnoError(const std::string& what, const std::string& path) {
  return absl::UnavailableError(
      absl::StrCat(what, " ", path, ": ", std::strerror(errno)));
}

// The mode a file created with 0666 would get under the process's umask (as
// std::ofstream would create it); mkstemp itself creates 0600.
mode_t DefaultFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Makes the rename durable: the folder entry itself must reach the disk.
absl::Status SyncFolder(const std::string& path) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return ErrnoError("cannot open folder", folder);
  // Some file systems do not support fsync on folders (EINVAL); the rename has
  // happened then and there is nothing more to do.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const absl::Status status = ErrnoError("cannot fsync folder", folder);
    ::close(fd);
    return status;
  }
  ::close(fd);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<AtomicFileWriter>> AtomicFileWriter::Create(
    const std::string& path) {
  const std::filesystem::path target(path);
  if (target.filename().empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot write ", path, ": not a file name"));
  }
  // Hidden, in the same folder (rename is atomic only within a file system),
  // unique per writer (mkstemp), so concurrent writers never share one.
  std::string pattern = (target.parent_path() /
                         ("." + target.filename().string() + ".tmp.XXXXXX"))
                            .string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) return ErrnoError("cannot create a temporary file for", path);
  const std::string temporary(name.data());
  if (::fchmod(fd, DefaultFileMode()) != 0) {
    const absl::Status status = ErrnoError("cannot chmod", temporary);
    ::close(fd);
    std::remove(temporary.c_str());
    return status;
  }
  return std::unique_ptr<AtomicFileWriter>(
      new AtomicFileWriter(path, temporary, fd));
}

AtomicFileWriter::AtomicFileWriter(std::string path, std::string temporary,
                                   int fd)
    : path_(std::move(path)), temporary_(std::move(temporary)), fd_(fd) {}

AtomicFileWriter::~AtomicFileWriter() {
  if (!committed_) Abandon();
}

void AtomicFileWriter::Abandon() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    std::remove(temporary_.c_str());
  }
}

absl::Status AtomicFileWriter::Append(const void* data, size_t size) {
  if (fd_ < 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot write ", path_, ": the writer was closed"));
  }
  const char* bytes = static_cast<const char*>(data);
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, bytes + written, size - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const absl::Status status = ErrnoError("cannot write", temporary_);
      Abandon();
      return status;
    }
    written += static_cast<size_t>(n);
  }
  return absl::OkStatus();
}

absl::Status AtomicFileWriter::Commit() {
  if (fd_ < 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("cannot write ", path_, ": the writer was closed"));
  }
  if (::fsync(fd_) != 0) {
    const absl::Status status = ErrnoError("cannot fsync", temporary_);
    Abandon();
    return status;
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const absl::Status status = ErrnoError("cannot close", temporary_);
    std::remove(temporary_.c_str());
    return status;
  }
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const absl::Status status =
        ErrnoError(absl::StrCat("cannot rename ", temporary_, " to"), path_);
    std::remove(temporary_.c_str());
    return status;
  }
  committed_ = true;
  return SyncFolder(path_);
}

absl::Status WriteFileAtomically(const std::string& path,
                                 const std::string& contents) {
  absl::StatusOr<std::unique_ptr<AtomicFileWriter>> writer =
      AtomicFileWriter::Create(path);
  if (!writer.ok()) return writer.status();
  if (absl::Status status = (*writer)->Append(contents.data(), contents.size());
      !status.ok()) {
    return status;
  }
  return (*writer)->Commit();
}

}  // namespace io
}  // namespace thermal_slam
