// Reads an MCAP file of ROS 2 messages with independent implementations
// (@mcap/core's indexed reader, @foxglove/rosmsg,
// @foxglove/rosmsg2-serialization, @foxglove/wasm-zstd) and prints, for
// tests/ros2_interop_test.cc:
//   topic TOPIC SCHEMA_NAME SCHEMA_ENCODING MESSAGE_ENCODING COUNT
//   field TOPIC first|last PATH VALUE
// for a few fields of the first and last message of each topic, in time
// order. Numbers print as JavaScript does (they round-trip to the double).
// Usage: node read_mcap.mjs FILE.mcap
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import zstd from "@foxglove/wasm-zstd";

const COMMON = ["header.stamp.sec", "header.stamp.nanosec", "header.frame_id"];
const FIELDS = {
  "sensor_msgs/msg/LaserScan": [...COMMON, "angle_min", "angle_increment",
    "range_max", "ranges.length", "ranges.10", "time_increment"],
  "sensor_msgs/msg/Imu": [...COMMON, "linear_acceleration.z",
    "angular_velocity.z", "orientation.w", "orientation_covariance.0"],
  "sensor_msgs/msg/Image": [...COMMON, "width", "height", "encoding", "step",
    "data.length", "data.0", "data.1"],
  "sensor_msgs/msg/CameraInfo": [...COMMON, "width", "height",
    "distortion_model", "k.0", "k.2", "k.5", "d.length"],
  "nav_msgs/msg/Odometry": [...COMMON, "child_frame_id",
    "pose.pose.position.x", "pose.pose.orientation.w"],
  "geometry_msgs/msg/PoseStamped": [...COMMON, "pose.position.x",
    "pose.position.y", "pose.position.z", "pose.orientation.z",
    "pose.orientation.w"],
  "nav_msgs/msg/OccupancyGrid": [...COMMON, "info.resolution", "info.width",
    "info.height", "info.origin.position.x", "info.origin.position.y",
    "data.length", "data.0"],
  "sensor_msgs/msg/PointCloud2": [...COMMON, "height", "width", "point_step",
    "row_step", "fields.length", "fields.0.name", "fields.3.name",
    "fields.3.offset", "fields.3.datatype", "data.length", "is_dense"],
};

function get(message, path) {
  let value = message;
  for (const key of path.split(".")) {
    if (value === undefined || value === null) return undefined;
    value = value[key];
  }
  return value;
}

async function main() {
  await zstd.isLoaded;
  const handle = await open(process.argv[2], "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: {
      zstd: (data, size) => zstd.decompress(data, Number(size)),
    },
  });
  const readers = new Map();
  const topics = new Map();
  for await (const message of reader.readMessages()) {
    const channel = reader.channelsById.get(message.channelId);
    const schema = reader.schemasById.get(channel.schemaId);
    if (!readers.has(schema.id)) {
      readers.set(schema.id, new MessageReader(
        parse(new TextDecoder().decode(schema.data), { ros2: true })));
    }
    const decoded = readers.get(schema.id).readMessage(message.data);
    let topic = topics.get(channel.topic);
    if (!topic) {
      topic = { schema, channel, count: 0, first: decoded };
      topics.set(channel.topic, topic);
    }
    topic.count += 1;
    topic.last = decoded;
  }
  for (const [name, topic] of topics) {
    console.log(["topic", name, topic.schema.name, topic.schema.encoding,
      topic.channel.messageEncoding, topic.count].join(" "));
    for (const which of ["first", "last"]) {
      for (const path of FIELDS[topic.schema.name] ?? COMMON) {
        console.log(["field", name, which, path,
          String(get(topic[which], path))].join(" "));
      }
    }
  }
  await handle.close();
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
