#ifndef THERMAL_SLAM_IO_CHUNK_COMPRESSION_H_
#define THERMAL_SLAM_IO_CHUNK_COMPRESSION_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// Chunk compression of MCAP files: "zstd" (libzstd), "lz4" (the LZ4 frame
// format, liblz4) or "" (none).

// Compresses 'size' bytes; InvalidArgument for an unknown algorithm.
absl::StatusOr<std::vector<uint8_t>> CompressChunk(
    const std::string& compression, const uint8_t* data, size_t size);

// Decompresses into exactly 'uncompressed_size' bytes; an error (DataLoss for
// damaged data, Unimplemented for an unknown algorithm) says what failed but
// not where: the caller names the file and the offset.
absl::StatusOr<std::vector<uint8_t>> DecompressChunk(
    const std::string& compression, const uint8_t* data, size_t size,
    uint64_t uncompressed_size);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_CHUNK_COMPRESSION_H_
