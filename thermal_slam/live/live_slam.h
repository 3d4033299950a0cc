#ifndef THERMAL_SLAM_THERMAL_SLAM_LIVE_LIVE_SLAM_H_
#define THERMAL_SLAM_THERMAL_SLAM_LIVE_LIVE_SLAM_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "mapping/id.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"
#include "thermal_slam/live/session_result.h"
#include "thermal_slam/thermal/reference_temperatures.h"

namespace thermal_slam {

// The pose of one matched laser scan, handed out as soon as local SLAM has
// matched it.
struct LivePose {
  int trajectory_id = 0;
  // The scan's stamp (sensor::LaserScan::time, the first beam).
  common::Time time;
  // The laser's pose in the trajectory's local frame: metres and a rotation,
  // planar (z = 0 at the laser, roll = pitch = 0). Local poses never jump.
  common::Rigid3d local_pose;
  // The laser's pose in the map frame (mapping/map_frame.h: the floor at
  // z = 0, the laser at sensors.laser_height_above_floor): local_pose mapped
  // with global SLAM's local-to-global transform as of this moment. It jumps
  // when a loop closure moves the map; the final poses come from Finish().
  common::Rigid3d global_pose;
  // Set when the scan became a trajectory node (the motion filter keeps only
  // some scans).
  std::optional<mapping::NodeId> node_id;
  // Wall time (seconds, steady clock) from the Push() of this scan to this
  // pose: waiting in the collator (for the other sensors to catch up) and
  // matching.
  double latency_s = 0.;
};

// What a LiveSlam needs besides the robot's options.
struct LiveSlamOptions {
  // Called with every LivePose, in scan order, on the thread whose Push()
  // (or Finish()) released the scan, before that call returns. It must not
  // call back into the LiveSlam; keep it short (it adds to the latency of the
  // scans behind it). May be empty (then poses are only in the final result).
  std::function<void(const LivePose&)> pose_callback;

  // Out-of-order tolerance of the collator (sensor/collator.h, the defaults
  // of configuration_files/collator.lua). Messages of the laser, the IMU and
  // the odometry (those of their topics that are set in options.sensors())
  // may arrive late with respect to each other by up to max_lag_seconds of
  // data time: a message is processed once each of these sensors has sent a
  // message at or after its stamp, or once a newer message is more than
  // max_lag_seconds newer, or once a queue holds more than max_queue_size
  // messages. So a configured sensor that does not send delays every scan by
  // max_lag_seconds: leave its topic empty. Messages with equal stamps go in
  // the order they arrived (as offline in the order of the file), so a late
  // message whose stamp equals another sensor's can change the result (on
  // the first 25 s of site_floor, seed 3, an IMU reading after instead of
  // before the scan of its stamp moved the trajectory by metres). Thermal
  // images and camera infos are never waited for: they
  // must arrive before a laser, IMU or odometry message stamped after them is
  // processed.
  int max_queue_size = 1000;
  double max_lag_seconds = 1.;

  // Continue from this state file (as `run --load_state`): its trajectories
  // are loaded frozen and the pushed data becomes a new trajectory.
  std::string load_state;
  // With load_state: only localise in the loaded map (`run --localize_only`).
  bool localize_only = false;
  // Session metadata of the saved state. An empty site name is taken from the
  // loaded state, else from the first input's file name without extension.
  std::string site_name;
  std::optional<double> hours_since_pour;
  // What the data came from (recorded in the state's session metadata).
  std::vector<std::string> inputs;
  // Contact readings to anchor the thermal map's temperatures to (`run
  // --reference_temperatures`, thermal_slam/thermal/reference_temperatures.h):
  // fitted at Finish() before anything is written, so that a probe off the
  // walls or outside the session fails Finish() with nothing written; the
  // correction goes into the thermal outputs (not the state) and the result.
  std::optional<thermal::ReferenceReadings> reference_temperatures;
  // How the probes are matched to the map and weighed.
  thermal::ProbeFitOptions reference_fit;
};

// SLAM on messages pushed as they arrive, with the same results as the
// offline `thermal_slam run` (which is built on it): local SLAM, global SLAM,
// the thermal plugin when options.thermal().enabled(), and at Finish() the
// final optimisation and the same output files.
//
//   LiveSlamOptions live_options;
//   live_options.pose_callback = [](const LivePose& pose) {
//     Publish(pose.time, pose.global_pose);
//   };
//   absl::StatusOr<std::unique_ptr<LiveSlam>> slam =
//       LiveSlam::Create(options, live_options);
//   // From the drivers' callbacks:
//   absl::Status status = (*slam)->Push({"/scan", scan});  // or IMU, ...
//   // At the end:
//   absl::StatusOr<SessionResult> result = (*slam)->Finish("out");
//
// Messages: sensor::SensorMessage{sensor_id, data} (sensor/sensor_message.h)
// where sensor_id is one of the topics of options.sensors() and data the
// type of that sensor: sensor::LaserScan on laser.topic, sensor::ImuData on
// imu.topic, sensor::OdometryData on odometry.topic, sensor::ThermalImage on
// thermal_camera.image_topic, sensor::CameraCalibration on
// thermal_camera.camera_info_topic. Stamps are the sensors' (common::Time);
// the data is in the sensor's own frame, SI units (see each struct).
//
// Thread safety: every method may be called from any thread; calls are
// serialised by one mutex, so drivers may push from their own threads. The
// work of a Push (local SLAM of the messages it releases, the thermal
// plugin's bookkeeping) runs on the calling thread; global SLAM and the
// thermal clouds run on background threads (mapping/pose_graph_2d.h,
// options.pose_graph() and options.thermal() set how many).
class LiveSlam {
 public:
  // Validates 'options' (an InvalidArgument naming the Lua key), creates the
  // thermal plugin and the map builder, loads live_options.load_state if set
  // and starts the trajectory.
  static absl::StatusOr<std::unique_ptr<LiveSlam>> Create(
      const proto::ThermalSlamOptions& options,
      LiveSlamOptions live_options = {});

  virtual ~LiveSlam() = default;

  // Hands one message to SLAM through the collator. OK when the message was
  // accepted (it is processed now or once the collator releases it; the poses
  // of scans it released went to the pose callback before this returns).
  // Otherwise the message is dropped, SLAM goes on, and the error says why:
  //  - InvalidArgument: an unknown sensor id, data of another type than the
  //    sensor's, non-finite values or negative ranges (naming the beam), an
  //    empty thermal image or one whose size differs from the camera
  //    calibration's;
  //  - OutOfRange: older than a message already processed (beyond the
  //    collator's tolerance), or older than the previous message of the same
  //    sensor (each sensor's own messages must arrive in order);
  //  - FailedPrecondition: after Finish().
  virtual absl::Status Push(sensor::SensorMessage message) = 0;

  // No more data: processes what the collator still holds (their poses go to
  // the callback), runs the final optimisation and writes what `thermal_slam
  // run` writes into 'output_dir' (state.pbstream, trajectory.tum, map.png,
  // map.pgm, map.yaml, the thermal outputs). Call once; later calls and
  // pushes are FailedPrecondition.
  virtual absl::StatusOr<SessionResult> Finish(
      const std::string& output_dir) = 0;

  // The id of the trajectory the pushed data builds.
  virtual int trajectory_id() const = 0;
  // Messages accepted so far and still held by the collator.
  virtual int64_t num_queued() const = 0;
};

}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_LIVE_LIVE_SLAM_H_
