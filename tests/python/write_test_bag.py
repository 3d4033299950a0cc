#!/usr/bin/python3
"""Writes a small ROS 1 bag with Python's rosbag for the ROS bag source tests.

usage: write_test_bag.py OUT.bag [none|bz2|lz4] [START_SECONDS] [--rgb8_images]

Contents (times relative to START, default 100 s; bag time = header stamp
except for the IMU reading going back in time, received at 0.095 s):
  /scan    sensor_msgs/LaserScan  5 scans of 10 beams at 0.0, 0.1, ... 0.4 s:
           ranges 1 2 NaN inf 0.1 11 3 4 5 6 (range_min 0.2, range_max 10),
           then one all-NaN scan at 0.5 s
  /imu     sensor_msgs/Imu  10 readings at 0.00 .. 0.09 s without orientation
           (covariance[0] = -1), one going back in time (0.05 s), one with an
           orientation at 0.20 s
  /thermal/image_raw  sensor_msgs/Image  a 4x3 16UC1 image (centikelvin
           29815 + row * 10 + col) at 0.15 s, an rgb8 image at 0.25 s; with
           --rgb8_images both are rgb8 (a camera with no usable image)
  /thermal/camera_info  sensor_msgs/CameraInfo  plumb_bob at 0.15 s,
           rational_polynomial at 0.25 s
  /odom    nav_msgs/Odometry  2 poses at 0.0 and 0.3 s
  /chatter std_msgs/String  3 messages (a topic the sensor setup does not name)
"""
import math
import struct
import sys

import rosbag
import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan
from std_msgs.msg import String


def stamp(seconds):
    return rospy.Time.from_sec(seconds)


def color_image(seconds):
    color = Image()
    color.header.stamp = stamp(seconds)
    color.header.frame_id = "thermal"
    color.height, color.width = 1, 2
    color.encoding = "rgb8"
    color.step = 6
    color.data = bytes(6)
    return color


def main():
    flags = [a for a in sys.argv[1:] if a.startswith("--")]
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if any(f != "--rgb8_images" for f in flags):
        sys.exit(__doc__)
    rgb8_images = "--rgb8_images" in flags
    out = args[0]
    compression = args[1] if len(args) > 1 else "none"
    start = float(args[2]) if len(args) > 2 else 100.0
    messages = []  # (topic, message, time)

    for k in range(6):
        scan = LaserScan()
        scan.header.stamp = stamp(start + 0.1 * k)
        scan.header.frame_id = "laser"
        scan.angle_min = -0.5
        scan.angle_max = 0.4
        scan.angle_increment = 0.1
        scan.time_increment = 0.001
        scan.scan_time = 0.1
        scan.range_min = 0.2
        scan.range_max = 10.0
        if k < 5:
            scan.ranges = [1., 2., float("nan"), float("inf"), 0.1, 11., 3., 4.,
                           5., 6. + k]
            scan.intensities = [float(i) for i in range(10)]
        else:
            scan.ranges = [float("nan")] * 10
        messages.append(("/scan", scan, scan.header.stamp))

    imu_times = [start + 0.01 * k for k in range(10)] + [start + 0.05]
    for k, t in enumerate(imu_times):
        imu = Imu()
        imu.header.stamp = stamp(t)
        imu.header.frame_id = "imu"
        imu.orientation_covariance[0] = -1.
        imu.linear_acceleration.x = 0.1 * k
        imu.linear_acceleration.z = 9.81
        imu.angular_velocity.z = 0.01 * k
        # The recorder received the late one after the others: its bag time
        # is later, its stamp earlier.
        received = stamp(start + 0.095) if k == 10 else imu.header.stamp
        messages.append(("/imu", imu, received))
    imu = Imu()
    imu.header.stamp = stamp(start + 0.2)
    imu.header.frame_id = "imu"
    half = math.radians(30.) / 2.
    imu.orientation.z = math.sin(half)
    imu.orientation.w = math.cos(half)
    imu.linear_acceleration.z = 9.81
    messages.append(("/imu", imu, imu.header.stamp))

    image = Image()
    image.header.stamp = stamp(start + 0.15)
    image.header.frame_id = "thermal"
    image.height, image.width = 3, 4
    image.encoding = "16UC1"
    image.is_bigendian = 0
    image.step = 8
    image.data = b"".join(struct.pack("<H", 29815 + r * 10 + c)
                          for r in range(3) for c in range(4))
    if rgb8_images:
        image = color_image(start + 0.15)
    messages.append(("/thermal/image_raw", image, image.header.stamp))
    color = color_image(start + 0.25)
    messages.append(("/thermal/image_raw", color, color.header.stamp))

    for t, model, d in [(0.15, "plumb_bob", [-0.1, 0.01, 0., 0., 0.]),
                        (0.25, "rational_polynomial", [0.] * 8)]:
        info = CameraInfo()
        info.header.stamp = stamp(start + t)
        info.header.frame_id = "thermal"
        info.width, info.height = 160, 120
        info.distortion_model = model
        info.D = d
        info.K = [147., 0., 79.5, 0., 147., 59.5, 0., 0., 1.]
        messages.append(("/thermal/camera_info", info, info.header.stamp))

    for k, t in enumerate([0.0, 0.3]):
        odom = Odometry()
        odom.header.stamp = stamp(start + t)
        odom.header.frame_id = "odom"
        odom.pose.pose.position.x = 1.5 * k
        odom.pose.pose.orientation.w = 1.
        messages.append(("/odom", odom, odom.header.stamp))

    for k in range(3):
        messages.append(("/chatter", String(data="hello %d" % k),
                         stamp(start + 0.01 * k)))

    with rosbag.Bag(out, "w", compression=compression) as bag:
        for topic, message, t in messages:
            bag.write(topic, message, t)


if __name__ == "__main__":
    main()
