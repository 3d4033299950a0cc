#ifndef THERMAL_SLAM_IO_ATOMIC_FILE_H_
#define THERMAL_SLAM_IO_ATOMIC_FILE_H_

#include <string>

#include "absl/status/status.h"

namespace thermal_slam {
namespace io {

// Writes 'contents' to 'path' so that 'path' holds either its old contents or
// the new ones, never a part: the bytes go to a temporary file in the same
// folder, which is flushed, fsync'ed and renamed over 'path'. On any failure
// (full disk, no permission) the temporary file is removed and 'path' is
// untouched.
absl::Status WriteFileAtomically(const std::string& path,
                                 const std::string& contents);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ATOMIC_FILE_H_
