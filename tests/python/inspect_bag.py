#!/usr/bin/python3
"""Reads a ROS 1 bag with Python's rosbag (an implementation independent of
ours) and prints what a test needs as plain text, one record per line.

  inspect_bag.py summary BAG
      TOPIC TYPE COUNT RATE_HZ FIRST_STAMP_NS LAST_STAMP_NS FRAME_ID
  inspect_bag.py scans BAG TOPIC EVERY
      every EVERY-th LaserScan: STAMP_NS ANGLE_MIN ANGLE_INCREMENT
      TIME_INCREMENT RANGE_MIN RANGE_MAX RANGES... (nan, inf, -inf as such)
  inspect_bag.py image BAG TOPIC INDEX
      the INDEX-th Image: "STAMP_NS WIDTH HEIGHT ENCODING", then the pixels
      (row major) on one line
  inspect_bag.py camera_info BAG TOPIC
      the first CameraInfo: WIDTH HEIGHT MODEL FRAME_ID K(9) D(n)
"""
import math
import struct
import sys

import rosbag


def stamp_ns(header):
    return header.stamp.secs * 1000000000 + header.stamp.nsecs


def summary(path):
    topics = {}
    messages = 0
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info()
        for topic, topic_info in info.topics.items():
            topics[topic] = {"type": topic_info.msg_type, "count": 0}
        for topic, message, _ in bag.read_messages():
            messages += 1
            entry = topics[topic]
            entry["count"] += 1
            stamp = stamp_ns(message.header)
            entry.setdefault("first_stamp", stamp)
            entry["last_stamp"] = stamp
            entry["frame_id"] = message.header.frame_id
    for entry in topics.values():
        span = (entry["last_stamp"] - entry["first_stamp"]) * 1e-9
        entry["rate_hz"] = (entry["count"] - 1) / span if span > 0 else 0.0
    return {"topics": topics, "messages": messages}


def encode_range(r):
    if math.isnan(r):
        return "nan"
    if math.isinf(r):
        return "inf" if r > 0 else "-inf"
    return repr(r)


def scans(path, topic, every):
    result = []
    with rosbag.Bag(path) as bag:
        for i, (_, m, _) in enumerate(bag.read_messages(topics=[topic])):
            if i % every:
                continue
            result.append({
                "stamp": stamp_ns(m.header),
                "angle_min": m.angle_min,
                "angle_increment": m.angle_increment,
                "time_increment": m.time_increment,
                "range_min": m.range_min,
                "range_max": m.range_max,
                "ranges": [encode_range(r) for r in m.ranges],
            })
    return result


def image(path, topic, index):
    with rosbag.Bag(path) as bag:
        for i, (_, m, _) in enumerate(bag.read_messages(topics=[topic])):
            if i != index:
                continue
            if m.encoding not in ("16UC1", "mono16"):
                raise SystemExit("unexpected encoding " + m.encoding)
            order = ">" if m.is_bigendian else "<"
            pixels = []
            for row in range(m.height):
                start = row * m.step
                pixels.extend(struct.unpack(order + "%dH" % m.width,
                                            m.data[start:start + 2 * m.width]))
            return {"stamp": stamp_ns(m.header), "width": m.width,
                    "height": m.height, "encoding": m.encoding,
                    "pixels": pixels}
    raise SystemExit("no image %d on %s" % (index, topic))


def camera_info(path, topic):
    with rosbag.Bag(path) as bag:
        for _, m, _ in bag.read_messages(topics=[topic]):
            return {"K": list(m.K), "D": list(m.D),
                    "distortion_model": m.distortion_model, "width": m.width,
                    "height": m.height, "frame_id": m.header.frame_id}
    raise SystemExit("no CameraInfo on " + topic)


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    command, path = argv[1], argv[2]
    lines = []
    if command == "summary":
        for topic, e in sorted(summary(path)["topics"].items()):
            lines.append("%s %s %d %.9f %d %d %s" % (
                topic, e["type"], e["count"], e["rate_hz"], e["first_stamp"],
                e["last_stamp"], e["frame_id"]))
    elif command == "scans":
        for scan in scans(path, argv[3], int(argv[4])):
            lines.append(" ".join(
                [str(scan["stamp"])] +
                [repr(scan[k]) for k in ("angle_min", "angle_increment",
                                         "time_increment", "range_min",
                                         "range_max")] + scan["ranges"]))
    elif command == "image":
        im = image(path, argv[3], int(argv[4]))
        lines.append("%d %d %d %s" % (im["stamp"], im["width"], im["height"],
                                      im["encoding"]))
        lines.append(" ".join(str(p) for p in im["pixels"]))
    elif command == "camera_info":
        c = camera_info(path, argv[3])
        lines.append(" ".join(
            [str(c["width"]), str(c["height"]), c["distortion_model"],
             c["frame_id"]] + [repr(v) for v in c["K"] + c["D"]]))
    else:
        raise SystemExit(__doc__)
    sys.stdout.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv)
