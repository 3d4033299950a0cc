#include "io/site_database_sha256.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr size_t kFileChunkBytes = 1 << 16;

std::string ToHex(const std::array<uint8_t, 32>& digest) {
  return absl::BytesToHexString(absl::string_view(
      reinterpret_cast<const char*>(digest.data()), digest.size()));
}

}  // namespace

Sha256::Sha256() { sha256_init(&context_); }

void Sha256::Update(const void* data, size_t size) {
  sha256_update(&context_, size, static_cast<const uint8_t*>(data));
}

std::array<uint8_t, 32> Sha256::Finish() {
  static_assert(SHA256_DIGEST_SIZE == 32, "SHA-256 digests are 32 bytes");
  std::array<uint8_t, 32> digest;
  sha256_digest(&context_, digest.size(), digest.data());
  return digest;
}

std::string Sha256Hex(const std::string& bytes) {
  Sha256 hash;
  hash.Update(bytes.data(), bytes.size());
  return ToHex(hash.Finish());
}

absl::StatusOr<std::string> Sha256HexOfFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return absl::NotFoundError(
        absl::StrCat("cannot open '", path, "': ", std::strerror(errno)));
  }
  Sha256 hash;
  std::string chunk(kFileChunkBytes, '\0');
  while (file) {
    file.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    hash.Update(chunk.data(), static_cast<size_t>(file.gcount()));
  }
  if (file.bad()) {
    return absl::DataLossError(
        absl::StrCat("error while reading '", path, "'"));
  }
  return ToHex(hash.Finish());
}

}  // namespace io
}  // namespace thermal_slam
