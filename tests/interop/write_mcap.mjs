// Writes an MCAP file of ROS 2 messages with independent implementations
// (@mcap/core, @foxglove/rosmsg, @foxglove/rosmsg2-serialization,
// @foxglove/wasm-zstd) for tests/ros2_interop_test.cc, which reads it with
// ThermalSLAM's reader and checks what this script put in.
// Usage: node write_mcap.mjs OUT.mcap
import { writeFileSync } from "node:fs";
import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import zstd from "@foxglove/wasm-zstd";

const HEADER = `
================================================================================
MSG: std_msgs/Header
# Two-integer timestamp and a frame.
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
`;
const VECTOR3 = `
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
`;
const QUATERNION = `
================================================================================
MSG: geometry_msgs/Quaternion
float64 x 0
float64 y 0
float64 z 0
float64 w 1
`;
const POSE = `
================================================================================
MSG: geometry_msgs/Pose
Point position
Quaternion orientation
================================================================================
MSG: geometry_msgs/Point
float64 x
float64 y
float64 z
` + QUATERNION;

const DEFINITIONS = {
  "sensor_msgs/msg/LaserScan": `std_msgs/Header header
float32 angle_min        # start angle of the scan [rad]
float32 angle_max
float32 angle_increment
float32 time_increment
float32 scan_time
float32 range_min
float32 range_max
float32[] ranges
float32[] intensities
` + HEADER,
  "sensor_msgs/msg/Imu": `std_msgs/Header header
geometry_msgs/Quaternion orientation
float64[9] orientation_covariance
geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance
geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance
` + HEADER + QUATERNION + VECTOR3,
  "sensor_msgs/msg/Image": `std_msgs/Header header
uint32 height
uint32 width
string encoding
uint8 is_bigendian
uint32 step
uint8[] data
` + HEADER,
  "sensor_msgs/msg/CameraInfo": `std_msgs/Header header
uint32 height
uint32 width
string distortion_model
float64[] d
float64[9]  k
float64[9]  r
float64[12] p
uint32 binning_x
uint32 binning_y
RegionOfInterest roi
` + HEADER + `
================================================================================
MSG: sensor_msgs/RegionOfInterest
uint32 x_offset
uint32 y_offset
uint32 height
uint32 width
bool do_rectify
`,
  "nav_msgs/msg/Odometry": `std_msgs/Header header
string child_frame_id
geometry_msgs/PoseWithCovariance pose
geometry_msgs/TwistWithCovariance twist
` + HEADER + `
================================================================================
MSG: geometry_msgs/PoseWithCovariance
Pose pose
float64[36] covariance
================================================================================
MSG: geometry_msgs/TwistWithCovariance
Twist twist
float64[36] covariance
================================================================================
MSG: geometry_msgs/Twist
Vector3  linear
Vector3  angular
` + POSE + VECTOR3,
  "std_msgs/msg/String": "string data\n",
};

const stamp = (nanoseconds) => ({
  sec: 1000 + Math.floor(nanoseconds / 1e9),
  nanosec: nanoseconds % 1e9,
});
const header = (nanoseconds, frame_id) => ({ stamp: stamp(nanoseconds), frame_id });
const zeros = (n) => new Array(n).fill(0);

// [topic, type, nanoseconds after 1000 s, message]
const messages = [];
for (let i = 0; i < 20; ++i) {
  const t = i * 50_000_000;
  const yaw = 0.01 * i;
  messages.push(["/imu", "sensor_msgs/msg/Imu", t, {
    header: header(t, "imu_link"),
    orientation: { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) },
    orientation_covariance: zeros(9),
    angular_velocity: { x: 0, y: 0, z: 0.02 * i },
    angular_velocity_covariance: zeros(9),
    linear_acceleration: { x: 0.1, y: -0.2, z: 9.8 + 0.001 * i },
    linear_acceleration_covariance: zeros(9),
  }]);
}
for (let i = 0; i < 5; ++i) {
  const t = i * 200_000_000 + 10_000_000;
  messages.push(["/scan", "sensor_msgs/msg/LaserScan", t, {
    header: header(t, "laser"),
    angle_min: -1.5, angle_max: 1.5, angle_increment: 0.5, time_increment: 0,
    scan_time: 0.1, range_min: 0.1, range_max: 20,
    ranges: Float32Array.from([1 + i, 2, 3, NaN, 4, 5, 6]),
    intensities: new Float32Array(0),
  }]);
}
for (let i = 0; i < 3; ++i) {
  const t = i * 300_000_000 + 20_000_000;
  const data = new Uint8Array(12);
  const view = new DataView(data.buffer);
  for (let k = 0; k < 6; ++k) view.setUint16(2 * k, 30000 + 100 * i + k, true);
  messages.push(["/thermal/image_raw", "sensor_msgs/msg/Image", t, {
    header: header(t, "thermal_optical"), height: 2, width: 3,
    encoding: "16UC1", is_bigendian: 0, step: 6, data,
  }]);
  messages.push(["/thermal/camera_info", "sensor_msgs/msg/CameraInfo", t, {
    header: header(t, "thermal_optical"), height: 120, width: 160,
    distortion_model: "plumb_bob", d: [0.1, 0, 0, 0, 0],
    k: [100, 0, 80, 0, 100, 60, 0, 0, 1], r: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    p: [100, 0, 80, 0, 0, 100, 60, 0, 0, 0, 1, 0], binning_x: 0, binning_y: 0,
    roi: { x_offset: 0, y_offset: 0, height: 0, width: 0, do_rectify: false },
  }]);
}
for (let i = 0; i < 4; ++i) {
  const t = i * 250_000_000 + 5_000_000;
  messages.push(["/odom", "nav_msgs/msg/Odometry", t, {
    header: header(t, "odom"), child_frame_id: "base_link",
    pose: {
      pose: { position: { x: 0.5 * i, y: -0.25 * i, z: 0 },
              orientation: { x: 0, y: 0, z: 0, w: 1 } },
      covariance: zeros(36),
    },
    twist: { twist: { linear: { x: 0.5, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } },
             covariance: zeros(36) },
  }]);
}
messages.push(["/chatter", "std_msgs/msg/String", 1, { data: "not a sensor" }]);

async function main() {
  await zstd.isLoaded;
  const chunks = [];
  let position = 0n;
  const writable = {
    position: () => position,
    write: async (buffer) => {
      chunks.push(Buffer.from(buffer));
      position += BigInt(buffer.byteLength);
    },
  };
  const writer = new McapWriter({
    writable,
    chunkSize: 2048,
    compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }),
  });
  await writer.start({ profile: "ros2", library: "tests/interop/write_mcap.mjs" });
  const channels = {};
  const writers = {};
  for (const [topic, type] of messages) {
    if (channels[topic] !== undefined) continue;
    const text = DEFINITIONS[type];
    writers[type] ??= new MessageWriter(parse(text, { ros2: true }));
    const schemaId = await writer.registerSchema({
      name: type, encoding: "ros2msg", data: new TextEncoder().encode(text),
    });
    channels[topic] = await writer.registerChannel({
      topic, schemaId, messageEncoding: "cdr", metadata: new Map(),
    });
  }
  // Written in the order of the list (topic by topic), not in time order: the
  // reader must sort them.
  const sequence = {};
  for (const [topic, type, t, message] of messages) {
    const time = 1000n * 1_000_000_000n + BigInt(t);
    sequence[topic] = (sequence[topic] ?? 0) + 1;
    await writer.addMessage({
      channelId: channels[topic], sequence: sequence[topic], logTime: time,
      publishTime: time, data: writers[type].writeMessage(message),
    });
  }
  await writer.end();
  writeFileSync(process.argv[2], Buffer.concat(chunks));
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
