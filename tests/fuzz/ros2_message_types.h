#ifndef THERMAL_SLAM_TESTS_FUZZ_ROS2_MESSAGE_TYPES_H_
#define THERMAL_SLAM_TESTS_FUZZ_ROS2_MESSAGE_TYPES_H_

#include <cstddef>
#include <cstdint>

#include "geometry_msgs/PoseStamped.h"
#include "nav_msgs/OccupancyGrid.h"
#include "nav_msgs/Odometry.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"
#include "sensor_msgs/MultiEchoLaserScan.h"
#include "sensor_msgs/PointCloud2.h"

namespace thermal_slam {
namespace fuzz {

// The inputs of the ROS 2 message fuzz targets are one byte naming the type
// (its value modulo kNumRos2Types, in this order) and then the CDR payload,
// encapsulation header included (as an MCAP or .db3 message holds it).
inline constexpr int kNumRos2Types = 9;

// Calls visit(T*) with a default-constructed message of the type 'selector'
// names.
template <typename Visitor>
void VisitRos2Type(uint8_t selector, const Visitor& visit) {
  switch (selector % kNumRos2Types) {
    case 0: {
      sensor_msgs::LaserScan m;
      return visit(&m);
    }
    case 1: {
      sensor_msgs::MultiEchoLaserScan m;
      return visit(&m);
    }
    case 2: {
      sensor_msgs::Imu m;
      return visit(&m);
    }
    case 3: {
      sensor_msgs::Image m;
      return visit(&m);
    }
    case 4: {
      sensor_msgs::CameraInfo m;
      return visit(&m);
    }
    case 5: {
      nav_msgs::Odometry m;
      return visit(&m);
    }
    case 6: {
      sensor_msgs::PointCloud2 m;
      return visit(&m);
    }
    case 7: {
      nav_msgs::OccupancyGrid m;
      return visit(&m);
    }
    default: {
      geometry_msgs::PoseStamped m;
      return visit(&m);
    }
  }
}

}  // namespace fuzz
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_FUZZ_ROS2_MESSAGE_TYPES_H_
