#ifndef THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_
#define THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_

#include <nettle/sha2.h>

#include <array>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// SHA-256 (FIPS 180-4), incremental, by nettle: it identifies state files in
// the site database.
class Sha256 {
 public:
  Sha256();
  void Update(const void* data, size_t size);
  // The digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Finish();

 private:
  sha256_ctx context_;
};

// Lower-case hex digest of 'bytes'.
std::string Sha256Hex(const std::string& bytes);

// Lower-case hex digest of the file's content; errors name the file.
absl::StatusOr<std::string> Sha256HexOfFile(const std::string& path);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_
