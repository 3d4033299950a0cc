#include "io/chunk_compression.h"

#include <cstring>
#include <memory>

#include "absl/strings/str_cat.h"
#include "lz4frame.h"
#include "zstd.h"

namespace thermal_slam {
namespace io {
namespace {

// zstd's default level: MCAP writers use it, and it reads several hundred
// MB/s.
constexpr int kZstdLevel = 3;

struct Lz4Context {
  LZ4F_dctx* context = nullptr;
  ~Lz4Context() {
    if (context != nullptr) LZ4F_freeDecompressionContext(context);
  }
};

absl::StatusOr<std::vector<uint8_t>> DecompressLz4(const uint8_t* data,
                                                   size_t size,
                                                   uint64_t uncompressed_size) {
  Lz4Context lz4;
  if (LZ4F_isError(
          LZ4F_createDecompressionContext(&lz4.context, LZ4F_VERSION))) {
    return absl::ResourceExhaustedError("lz4: cannot create a context");
  }
  std::vector<uint8_t> out(uncompressed_size);
  size_t in_done = 0, out_done = 0;
  while (in_done < size) {
    size_t in_size = size - in_done;
    size_t out_size = out.size() - out_done;
    const size_t result = LZ4F_decompress(lz4.context, out.data() + out_done,
                                          &out_size, data + in_done, &in_size,
                                          /*options=*/nullptr);
    if (LZ4F_isError(result)) {
      return absl::DataLossError(absl::StrCat(
          "lz4 frame does not decompress (", LZ4F_getErrorName(result),
          ") at compressed byte ", in_done));
    }
    in_done += in_size;
    out_done += out_size;
    if (result == 0) break;  // the frame is complete
    if (in_size == 0 && out_size == 0) {
      return absl::DataLossError(absl::StrCat("lz4 frame needs more than the ",
                                              uncompressed_size,
                                              " bytes the chunk declares"));
    }
  }
  if (out_done != uncompressed_size || in_done != size) {
    return absl::DataLossError(absl::StrCat(
        "lz4 frame gave ", out_done, " bytes from ", in_done, " of ", size,
        " compressed bytes; the chunk declares ", uncompressed_size));
  }
  return out;
}

}  // namespace

absl::StatusOr<std::vector<uint8_t>> CompressChunk(
    const std::string& compression, const uint8_t* data, size_t size) {
  if (compression.empty()) return std::vector<uint8_t>(data, data + size);
  if (compression == "zstd") {
    std::vector<uint8_t> out(ZSTD_compressBound(size));
    const size_t result =
        ZSTD_compress(out.data(), out.size(), data, size, kZstdLevel);
    if (ZSTD_isError(result)) {
      return absl::InternalError(
          absl::StrCat("zstd: ", ZSTD_getErrorName(result)));
    }
    out.resize(result);
    return out;
  }
  if (compression == "lz4") {
    std::vector<uint8_t> out(LZ4F_compressFrameBound(size, nullptr));
    const size_t result =
        LZ4F_compressFrame(out.data(), out.size(), data, size, nullptr);
    if (LZ4F_isError(result)) {
      return absl::InternalError(
          absl::StrCat("lz4: ", LZ4F_getErrorName(result)));
    }
    out.resize(result);
    return out;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "unknown chunk compression '", compression, "' (zstd, lz4 or none)"));
}

absl::StatusOr<std::vector<uint8_t>> DecompressChunk(
    const std::string& compression, const uint8_t* data, size_t size,
    uint64_t uncompressed_size) {
  if (compression.empty()) {
    if (size != uncompressed_size) {
      return absl::DataLossError(absl::StrCat("uncompressed chunk of ", size,
                                              " bytes declares ",
                                              uncompressed_size));
    }
    return std::vector<uint8_t>(data, data + size);
  }
  if (compression == "zstd") {
    std::vector<uint8_t> out(uncompressed_size);
    const size_t result = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(result)) {
      return absl::DataLossError(absl::StrCat("zstd data does not decompress (",
                                              ZSTD_getErrorName(result), ")"));
    }
    if (result != uncompressed_size) {
      return absl::DataLossError(absl::StrCat("zstd data gave ", result,
                                              " bytes; the chunk declares ",
                                              uncompressed_size));
    }
    return out;
  }
  if (compression == "lz4") return DecompressLz4(data, size, uncompressed_size);
  return absl::UnimplementedError(absl::StrCat(
      "unknown chunk compression '", compression, "' (zstd, lz4 or none)"));
}

}  // namespace io
}  // namespace thermal_slam
