#!/usr/bin/python3
"""Reads a thermal_slam state file (state.pbstream) without thermal_slam.

Needs only Debian's python3-protobuf and protoc (protobuf-compiler): the
Python modules of proto/*.proto are generated into a temporary folder at run
time. Verifies the framing (magic, format version, per-record CRC-32, end
marker with record count and file CRC-32; layout in io/proto_stream.h) and
prints a summary of the records (proto/state.proto).

  scripts/read_state.py OUT/state.pbstream          # summary for people
  scripts/read_state.py --json OUT/state.pbstream   # the same as JSON
  scripts/read_state.py --json --cloud=0,12 FILE     # also node (0, 12)'s
                                                     # thermal cloud, decoded

Frames (proto/state.proto): node and submap global poses are in the map frame
of every output (the floor at z = 0, the laser at z = its trajectory's
sensors.laser_height_above_floor) from content version 3 on, in the laser plane
(z = 0) in version 2. A decoded cloud is in its node frame (the laser at the
origin): the node's global_pose places it in the map frame, with no offset.

Exit code 0 for an intact file, 1 (with the reason on stderr) otherwise.
"""

import argparse
import collections
import glob
import importlib
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

MAGIC = b"\x89TSLAM\r\n"
SUPPORTED_FORMAT_VERSION = 1
END_MARKER = 0xFFFFFFFFFFFFFFFF
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class StateFileError(Exception):
    pass


def load_state_pb2(proto_root, work_dir):
    """Generates the Python modules of proto_root/proto/*.proto and imports
    proto.state_pb2."""
    protos = sorted(glob.glob(os.path.join(proto_root, "proto", "*.proto")))
    if not protos:
        raise StateFileError("no .proto files in %s/proto" % proto_root)
    subprocess.run(["protoc", "-I", proto_root, "--python_out=" + work_dir] +
                   protos, check=True)
    # A regular package, so that no other installed 'proto' module shadows it.
    open(os.path.join(work_dir, "proto", "__init__.py"), "w").close()
    sys.path.insert(0, work_dir)
    return importlib.import_module("proto.state_pb2")


def read_records(path, state_pb2):
    """Yields (offset, StateRecord) for every record; raises StateFileError."""
    with open(path, "rb") as f:
        data = f.read()
    if not data:
        raise StateFileError("%s is empty (0 bytes): not a thermal_slam state "
                             "file" % path)
    if data[:len(MAGIC)] != MAGIC[:min(len(data), len(MAGIC))]:
        raise StateFileError("%s is not a thermal_slam state file: wrong magic "
                             "number" % path)
    if len(data) < len(MAGIC) + 4:
        raise StateFileError("%s is truncated inside the file header" % path)
    (version,) = struct.unpack_from("<I", data, len(MAGIC))
    if version == 0 or version > SUPPORTED_FORMAT_VERSION:
        raise StateFileError(
            "%s has state file format version %d; this script reads version "
            "%d" % (path, version, SUPPORTED_FORMAT_VERSION))
    offset = len(MAGIC) + 4
    index = 0
    while True:
        where = "%s: record %d at byte %d" % (path, index, offset)
        if len(data) - offset < 8:
            raise StateFileError(where + ": truncated, no end marker")
        (size,) = struct.unpack_from("<Q", data, offset)
        if size == END_MARKER:
            if len(data) - offset < 20:
                raise StateFileError(where + ": truncated inside the end marker")
            (count, file_crc) = struct.unpack_from("<QI", data, offset + 8)
            if zlib.crc32(data[:offset + 16]) != file_crc:
                raise StateFileError(where + ": end marker: file CRC-32 mismatch")
            if count != index:
                raise StateFileError(where + ": end marker says %d records, the "
                                     "file holds %d" % (count, index))
            if offset + 20 != len(data):
                raise StateFileError(where + ": %d bytes after the end marker" %
                                     (len(data) - offset - 20))
            return
        if size > len(data) - offset - 12:
            raise StateFileError(where + ": length %d exceeds the file" % size)
        (crc,) = struct.unpack_from("<I", data, offset + 8)
        body = data[offset + 12:offset + 12 + size]
        if zlib.crc32(body) != crc:
            raise StateFileError(where + ": CRC-32 mismatch")
        try:
            record = state_pb2.StateRecord.FromString(zlib.decompress(body))
        except zlib.error as e:
            raise StateFileError(where + ": zlib: %s" % e)
        except Exception as e:  # google.protobuf.message.DecodeError
            raise StateFileError(where + ": cannot parse: %s" % e)
        yield offset, record
        offset += 12 + size
        index += 1


# Delta orders of ThermalCloudState's float columns (proto/state.proto).
CLOUD_DELTA_ORDERS = {"run_x": 0, "run_y": 0, "run_normal_x": 0,
                      "run_normal_y": 0, "z_values": 0, "temperature": 0,
                      "range": 2, "incidence": 2, "footprint": 1}


def unpack_float_column(data, count, delta_order, what):
    """A "float column" of proto/state.proto: byte planes of float32 bit
    patterns, delta-coded delta_order times (mod 2^32)."""
    if len(data) != 4 * count:
        raise StateFileError("%s has %d bytes, expected %d" %
                             (what, len(data), 4 * count))
    bits = [data[i] | data[count + i] << 8 | data[2 * count + i] << 16 |
            data[3 * count + i] << 24 for i in range(count)]
    for _ in range(delta_order):
        for i in range(1, count):
            bits[i] = (bits[i] + bits[i - 1]) & 0xFFFFFFFF
    return list(struct.unpack("<%df" % count, struct.pack("<%dI" % count,
                                                          *bits)))


def decode_thermal_cloud(cloud):
    """The points of a ThermalCloudState as a dict of per-point lists."""
    what = "thermal cloud of node (%d, %d)" % (cloud.node_id.trajectory_id,
                                              cloud.node_id.node_index)
    n = cloud.num_points
    runs = len(cloud.run_length)
    if len(cloud.run_column_delta) != runs or sum(cloud.run_length) != n:
        raise StateFileError(what + ": runs do not add up to num_points")
    columns = {}
    for name, order in CLOUD_DELTA_ORDERS.items():
        data = getattr(cloud, name)
        count = runs if name.startswith("run_") else (
            len(data) // 4 if name == "z_values" else n)
        columns[name] = unpack_float_column(data, count, order,
                                            what + ": column " + name)
    points = {key: [] for key in ("x", "y", "z", "normal_x", "normal_y",
                                  "column", "temperature", "range",
                                  "incidence", "footprint")}
    column = 0
    for r, length in enumerate(cloud.run_length):
        column += cloud.run_column_delta[r]
        for _ in range(length):
            points["x"].append(columns["run_x"][r])
            points["y"].append(columns["run_y"][r])
            points["normal_x"].append(columns["run_normal_x"][r])
            points["normal_y"].append(columns["run_normal_y"][r])
            points["column"].append(column)
    if len(cloud.z_index) != n:
        raise StateFileError(what + ": z_index has %d entries, expected %d" %
                             (len(cloud.z_index), n))
    points["z"] = [columns["z_values"][k] for k in cloud.z_index]
    for name in ("temperature", "range", "incidence", "footprint"):
        points[name] = columns[name]
    return points


def summarize(path, state_pb2, cloud_node=None):
    counts = collections.OrderedDict(
        (field.name, 0)
        for field in state_pb2.StateRecord.DESCRIPTOR.oneofs_by_name["record"].fields)
    summary = {"file": path, "format_version": None, "records": 0,
               "records_by_kind": counts, "thermal_cloud_points": 0,
               "thermal_map_points": 0, "node_points": 0, "trajectories": [],
               "frozen_trajectories": []}
    with open(path, "rb") as f:
        header = f.read(len(MAGIC) + 4)
    for _, record in read_records(path, state_pb2):
        kind = record.WhichOneof("record")
        if kind is None:
            raise StateFileError("%s: record %d holds no field" %
                                 (path, summary["records"]))
        counts[kind] += 1
        summary["records"] += 1
        if kind == "header":
            summary["content_version"] = record.header.content_version
            summary["software_version"] = record.header.software_version
        elif kind == "session":
            summary["site_name"] = record.session.site_name
            summary["robot_name"] = record.session.robot_name
            if record.session.HasField("hours_since_pour"):
                summary["hours_since_pour"] = record.session.hours_since_pour
        elif kind == "trajectory":
            summary["trajectories"].append(record.trajectory.trajectory_id)
            if record.trajectory.frozen:
                summary["frozen_trajectories"].append(
                    record.trajectory.trajectory_id)
        elif kind == "node":
            summary["node_points"] += len(
                record.node.filtered_gravity_aligned_point_cloud.xyz) // 3
        elif kind == "thermal_cloud":
            cloud = record.thermal_cloud
            summary["thermal_cloud_points"] += cloud.num_points
            if cloud_node == (cloud.node_id.trajectory_id,
                              cloud.node_id.node_index):
                summary["cloud"] = decode_thermal_cloud(cloud)
        elif kind == "thermal_map":
            summary["thermal_map_points"] += len(record.thermal_map.temperature)
            if record.thermal_map.temperature:
                t = record.thermal_map.temperature
                summary["thermal_map_temperature_min"] = min(t)
                summary["thermal_map_temperature_max"] = max(t)
    (summary["format_version"],) = struct.unpack_from("<I", header, len(MAGIC))
    return summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("state_file")
    parser.add_argument("--json", action="store_true",
                        help="print the summary as one JSON object")
    parser.add_argument("--cloud", metavar="TRAJECTORY,NODE",
                        help="also decode this node's thermal cloud (JSON "
                        "key 'cloud', values rounded to 4 decimals)")
    parser.add_argument("--proto_root", default=REPO_ROOT,
                        help="folder holding proto/*.proto (default: the repo)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="read_state_") as work_dir:
        try:
            state_pb2 = load_state_pb2(args.proto_root, work_dir)
            cloud_node = (tuple(int(v) for v in args.cloud.split(","))
                          if args.cloud else None)
            summary = summarize(args.state_file, state_pb2, cloud_node)
            if "cloud" in summary:
                summary["cloud"] = {
                    key: [round(v, 4) for v in values]
                    for key, values in summary["cloud"].items()}
        except (StateFileError, OSError, subprocess.CalledProcessError) as e:
            print("read_state.py: error: %s" % e, file=sys.stderr)
            return 1
    if args.json:
        print(json.dumps(summary, sort_keys=True))
        return 0
    print("file: %s" % summary["file"])
    print("format version: %d" % summary["format_version"])
    for key in ("content_version", "software_version", "site_name",
                "robot_name", "hours_since_pour"):
        if key in summary:
            print("%s: %s" % (key.replace("_", " "), summary[key]))
    print("records: %d" % summary["records"])
    for kind, count in summary["records_by_kind"].items():
        print("  %s: %d" % (kind, count))
    print("trajectories: %s (frozen: %s)" %
          (summary["trajectories"], summary["frozen_trajectories"]))
    print("node points: %d" % summary["node_points"])
    print("thermal cloud points: %d" % summary["thermal_cloud_points"])
    if "cloud" in summary:
        print("cloud %s: %d points" % (args.cloud,
                                       len(summary["cloud"]["temperature"])))
    print("thermal map points: %d" % summary["thermal_map_points"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
