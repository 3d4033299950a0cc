#include "thermal_slam/thermal/thermal_state_packing.h"

#include <cstdint>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace thermal {

std::string PackFloatColumn(const std::vector<float>& values,
                            const int delta_order) {
  const size_t n = values.size();
  std::vector<uint32_t> bits(n);
  if (n > 0) std::memcpy(bits.data(), values.data(), 4 * n);
  for (int pass = 0; pass < delta_order; ++pass) {
    for (size_t i = n; i-- > 1;) bits[i] -= bits[i - 1];
  }
  std::string bytes(4 * n, '\0');
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      bytes[k * n + i] = static_cast<char>((bits[i] >> (8 * k)) & 0xffu);
    }
  }
  return bytes;
}

absl::StatusOr<std::vector<float>> UnpackFloatColumn(
    const std::string& bytes, const size_t expected_values,
    const int delta_order, const std::string& what, const std::string& column) {
  if (bytes.size() != 4 * expected_values) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": column ", column, " has ", bytes.size(),
                     " bytes, expected 4 * ", expected_values));
  }
  const size_t n = expected_values;
  std::vector<uint32_t> bits(n, 0);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  for (int k = 0; k < 4; ++k) {
    const unsigned char* plane = data + k * n;
    for (size_t i = 0; i < n; ++i) {
      bits[i] |= static_cast<uint32_t>(plane[i]) << (8 * k);
    }
  }
  for (int pass = 0; pass < delta_order; ++pass) {
    for (size_t i = 1; i < n; ++i) bits[i] += bits[i - 1];
  }
  std::vector<float> values(n);
  if (n > 0) std::memcpy(values.data(), bits.data(), 4 * n);
  return values;
}

}  // namespace thermal
}  // namespace thermal_slam
