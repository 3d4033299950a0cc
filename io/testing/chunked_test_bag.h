#ifndef THERMAL_SLAM_IO_TESTING_CHUNKED_TEST_BAG_H_
#define THERMAL_SLAM_IO_TESTING_CHUNKED_TEST_BAG_H_

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "rosbag/bag.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"

namespace thermal_slam {
namespace io {
namespace testing {

// Writes a bag of many small chunks with librosbag: 'num_imu' IMU readings on
// /imu at 100 Hz from 'start_seconds' and a LaserScan of 90 beams on /scan
// after every tenth, each message at its own stamp (the bag time), chunks of
// about 'chunk_threshold' bytes. 'type': rosbag::compression::Uncompressed,
// BZ2 or LZ4.
inline void WriteChunkedTestBag(const std::string& path,
                                rosbag::compression::CompressionType type,
                                int num_imu, uint32_t chunk_threshold,
                                double start_seconds = 100.) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(type);
  bag.setChunkThreshold(chunk_threshold);
  for (int i = 0; i < num_imu; ++i) {
    const ros::Time time(start_seconds + 0.01 * i);
    sensor_msgs::Imu imu;
    imu.header.seq = i;
    imu.header.stamp = time;
    imu.header.frame_id = "imu";
    imu.orientation_covariance[0] = -1.;
    imu.linear_acceleration.x = 0.001 * i;
    imu.linear_acceleration.z = 9.81;
    bag.write("/imu", time, imu);
    if (i % 10 != 9) continue;
    const ros::Time scan_time(start_seconds + 0.01 * i + 0.005);
    sensor_msgs::LaserScan scan;
    scan.header.seq = i / 10;
    scan.header.stamp = scan_time;
    scan.header.frame_id = "laser";
    scan.angle_min = -1.;
    scan.angle_increment = 0.02;
    scan.angle_max = scan.angle_min + 89 * scan.angle_increment;
    scan.range_min = 0.1;
    scan.range_max = 30.;
    for (int b = 0; b < 90; ++b) scan.ranges.push_back(1. + 0.01 * (i + b));
    bag.write("/scan", scan_time, scan);
  }
  bag.close();
}

inline std::string ReadWholeFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

inline void WriteWholeFile(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << bytes;
}

// Inverts 16 bytes in the middle of the data at 'data_position' and, with
// 'head', its first 64 (a chunk's first record header, or the head of its
// compressed stream).
inline void FlipChunkData(std::string* bytes, uint64_t data_position,
                          uint32_t data_size, bool head = true) {
  for (uint64_t i = 0; head && i < 64 && i < data_size; ++i) {
    (*bytes)[data_position + i] =
        static_cast<char>(~(*bytes)[data_position + i]);
  }
  for (uint64_t i = data_size / 2; i < data_size / 2 + 16 && i < data_size;
       ++i) {
    (*bytes)[data_position + i] =
        static_cast<char>(~(*bytes)[data_position + i]);
  }
}

}  // namespace testing
}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_TESTING_CHUNKED_TEST_BAG_H_
