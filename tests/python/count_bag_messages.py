#!/usr/bin/python3
"""Prints 'TOPIC COUNT' for every topic of a ROS bag, read with Python's rosbag
(an independent count for the tests of the C++ ROS bag source)."""
import sys

import rosbag

with rosbag.Bag(sys.argv[1]) as bag:
    for topic, info in sorted(bag.get_type_and_topic_info().topics.items()):
        print(topic, info.message_count)
