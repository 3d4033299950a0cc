#ifndef THERMAL_SLAM_IO_ATOMIC_FILE_H_
#define THERMAL_SLAM_IO_ATOMIC_FILE_H_

#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// Writes 'contents' to 'path' so that 'path' holds either its old contents or
// the new ones, never a part: the bytes go to a temporary file in the same
// folder, which is flushed, fsync'ed and renamed over 'path', then the folder
// is fsync'ed. On any failure (full disk, no permission) the temporary file is
// removed and 'path' is untouched.
absl::Status WriteFileAtomically(const std::string& path,
                                 const std::string& contents);

// The streaming form of WriteFileAtomically, for files too large to build in
// memory: Append() writes to a uniquely named temporary file in the target's
// folder; Commit() fsyncs it, renames it over the target and fsyncs the folder.
// Destroying the writer without a successful Commit() removes the temporary
// file and leaves the target as it was.
class AtomicFileWriter {
 public:
  static absl::StatusOr<std::unique_ptr<AtomicFileWriter>> Create(
      const std::string& path);
  ~AtomicFileWriter();

  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  absl::Status Append(const void* data, size_t size);
  absl::Status Commit();

  const std::string& temporary_path() const { return temporary_; }

 private:
  AtomicFileWriter(std::string path, std::string temporary, int fd);
  void Abandon();

  const std::string path_;
  const std::string temporary_;
  int fd_;
  bool committed_ = false;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ATOMIC_FILE_H_
