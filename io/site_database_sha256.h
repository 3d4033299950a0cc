#ifndef THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_
#define THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_

#include <array>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// SHA-256 (FIPS 180-4), incremental. Written here because none of the
// libraries we already link exposes it (OpenSSL/libcrypto is not a
// dependency); it identifies state files in the site database.
class Sha256 {
 public:
  Sha256();
  void Update(const void* data, size_t size);
  // The digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Finish();

 private:
  void ProcessBlock(const uint8_t* block);

  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> buffer_;
  size_t buffer_size_ = 0;
  uint64_t total_bytes_ = 0;
};

// Lower-case hex digest of 'bytes'.
std::string Sha256Hex(const std::string& bytes);

// Lower-case hex digest of the file's content; errors name the file.
absl::StatusOr<std::string> Sha256HexOfFile(const std::string& path);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_SITE_DATABASE_SHA256_H_
