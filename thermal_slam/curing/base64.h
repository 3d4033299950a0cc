#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_BASE64_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_BASE64_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace curing {

// Standard base64 (RFC 4648 section 4, with '=' padding), for data: URIs.
std::string Base64Encode(const std::vector<unsigned char>& bytes);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_BASE64_H_
