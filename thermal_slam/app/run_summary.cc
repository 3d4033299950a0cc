#include "thermal_slam/app/run_summary.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace thermal_slam {
namespace app {
namespace {

// "N (P%)" of 'total'.
std::string CountAndPercent(const int64_t count, const int64_t total) {
  return absl::StrFormat(
      "%d (%.1f%%)", count,
      total > 0 ? 100. * static_cast<double>(count) / static_cast<double>(total)
                : 0.);
}

// The report of 'topic' (nullptr if the source saw nothing on it).
const sensor::TopicReport* FindTopic(const sensor::SourceReport& report,
                                     const std::string& topic) {
  const auto it = report.topics.find(topic);
  return it == report.topics.end() ? nullptr : &it->second;
}

// "2 unsupported encoding 'rgb8' (...), 1 header stamp zero".
std::string RejectedReasons(const sensor::TopicReport& topic) {
  std::vector<std::string> reasons;
  for (const auto& [reason, count] : topic.rejected_reasons) {
    reasons.push_back(absl::StrCat(count, " ", reason));
  }
  return absl::StrJoin(reasons, ", ");
}

bool AnyReasonStartsWith(const sensor::TopicReport& topic,
                         const std::string& prefix) {
  for (const auto& [reason, count] : topic.rejected_reasons) {
    if (absl::StartsWith(reason, prefix)) return true;
  }
  return false;
}

// Why the camera gave no usable image and what to set; an empty 'why' when
// it is not the camera's fault.
struct MissingThermalCause {
  std::string why;
  std::string fix;
};

MissingThermalCause FindMissingThermalCause(
    const proto::ThermalSlamOptions& options,
    const sensor::SourceReport& report,
    const thermal::ThermalPlugin::Statistics& statistics) {
  const proto::ThermalCameraOptions& camera =
      options.sensors().thermal_camera();
  const std::string& topic = camera.image_topic();
  const sensor::TopicReport* images = FindTopic(report, topic);
  // A host's own source may not report: the plugin counts what reached it.
  const int64_t delivered = std::max<int64_t>(
      images != nullptr ? images->messages : 0, statistics.num_images);
  const int64_t rejected = images != nullptr ? images->rejected : 0;
  const std::string arrived =
      absl::StrCat(delivered + rejected, " images arrived on ", topic);
  if (delivered + rejected == 0) {
    return {absl::StrCat("no message arrived on ", topic),
            "Set sensors.thermal_camera.image_topic to the topic of the "
            "camera's images"};
  }
  if (delivered == 0) {
    return {
        absl::StrCat(arrived, ", none usable (", RejectedReasons(*images), ")"),
        AnyReasonStartsWith(*images, "unsupported encoding")
            ? "Record the camera's radiometric image (16UC1/mono16 "
              "centikelvin, 32FC1 degrees Celsius, or mono8/8UC1 counts "
              "scaled by sensors.thermal_camera.encoding), not a colour "
              "rendering"
            : absl::StrCat("Check that ", topic,
                           " carries the thermal camera's "
                           "sensor_msgs/Image")};
  }
  if (statistics.num_nodes == 0) return {};
  if (statistics.num_decode_errors > 0) {
    return {absl::StrCat(arrived, ", none decoded (first error: ",
                         statistics.first_error.message(), ")"),
            "Check sensors.thermal_camera.encoding and that the calibration's "
            "image size is the camera's"};
  }
  if (statistics.num_nodes_without_calibration > 0) {
    std::string why = absl::StrCat(arrived,
                                   ", none used: no usable camera "
                                   "calibration arrived on ",
                                   camera.camera_info_topic());
    const sensor::TopicReport* info =
        FindTopic(report, camera.camera_info_topic());
    if (info != nullptr && info->rejected > 0) {
      absl::StrAppend(&why, " (", RejectedReasons(*info), ")");
    }
    return {why,
            "Set sensors.thermal_camera.camera_info_topic to the camera's "
            "CameraInfo topic, or leave it empty and set "
            "sensors.thermal_camera.intrinsics"};
  }
  return {
      absl::StrFormat("%s, none within "
                      "thermal.projection.max_image_time_offset_s "
                      "(%g s) of a node",
                      arrived,
                      options.thermal().projection().max_image_time_offset_s()),
      "Check the camera's clock against the laser's, or raise "
      "thermal.projection.max_image_time_offset_s"};
}

}  // namespace

std::string DamagedInputSummary(const sensor::SourceReport& report) {
  const std::vector<sensor::DamagedPart>& parts = report.damaged_parts;
  if (parts.empty()) return "";
  const sensor::DamageTotals totals = sensor::TotalDamage(parts);
  std::string out = absl::StrCat(
      "damaged input: ", parts.size(), parts.size() == 1 ? " part" : " parts",
      " skipped, ", totals.bytes, " bytes, ", totals.messages_lost,
      " messages lost",
      totals.some_unknown
          ? " (and an unknown number where no intact index counts them)"
          : "",
      ":\n");
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i == kMaxDamagedPartLines) {
      absl::StrAppend(&out, "  ... and ", parts.size() - i, " more\n");
      break;
    }
    const sensor::DamagedPart& part = parts[i];
    absl::StrAppend(
        &out, "  ", part.path, ": ",
        part.position >= 0 ? absl::StrCat("byte ", part.position, ", ") : "",
        part.size, " bytes, ",
        part.messages_lost >= 0 ? absl::StrCat(part.messages_lost)
                                : std::string("unknown"),
        " messages lost: ", part.reason, "\n");
  }
  return out;
}

std::string ThermalOdometrySummary(
    const thermal::ThermalPlugin::Statistics& statistics) {
  const int asked = statistics.num_odometry_requests;
  if (asked == 0) return "";
  std::string out = absl::StrCat(
      "  thermal odometry: asked along ", asked,
      " scans' unfixed direction: ", statistics.num_odometry_fixed, " fixed, ",
      statistics.num_odometry_flat,
      " on thermally flat walls (too little texture along the direction), ",
      statistics.num_odometry_without_frame, " without a new frame; ",
      absl::StrFormat("%.1f", statistics.odometry_seconds),
      " s in thermal odometry\n");
  const int with_frame = asked - statistics.num_odometry_without_frame;
  if (with_frame > 0 && 2 * statistics.num_odometry_flat > with_frame) {
    absl::StrAppend(&out,
                    "  the walls were thermally flat where the laser fixed "
                    "one direction only: the motion prediction placed most of "
                    "those scans\n");
  }
  return out;
}

std::string MissingThermalCameraWarning(
    const proto::ThermalSlamOptions& options,
    const sensor::SourceReport& report,
    const thermal::ThermalPlugin::Statistics& statistics) {
  if (!options.thermal().enabled() || statistics.num_images_decoded > 0) {
    return "";
  }
  const MissingThermalCause cause =
      FindMissingThermalCause(options, report, statistics);
  if (cause.why.empty()) return "";
  return absl::StrCat(
      "warning: thermal camera: ", cause.why, ", so there is no thermal map. ",
      cause.fix,
      "; or set thermal.enabled = false for a robot without a thermal camera. "
      "--allow_missing_thermal lets such a run exit 0.\n");
}

std::string LocalSlamSummary(
    const mapping::LocalTrajectoryBuilder2D::Statistics& statistics) {
  std::string out = absl::StrCat("local SLAM: ", statistics.num_scans,
                                 " scans, ", statistics.num_nodes, " nodes\n");
  if (statistics.num_scans_before_imu > 0) {
    absl::StrAppend(
        &out, "  scans before the IMU's first reading (skipped): ",
        CountAndPercent(statistics.num_scans_before_imu, statistics.num_scans),
        "\n");
  }
  absl::StrAppend(
      &out, "  scans without an IMU reading (taken as level): ",
      CountAndPercent(statistics.num_scans_without_imu, statistics.num_scans),
      "\n");
  absl::StrAppend(&out, "  scans skipped, too few points: ",
                  CountAndPercent(statistics.num_scans_too_few_points,
                                  statistics.num_scans),
                  "\n");
  absl::StrAppend(&out,
                  "  nodes left out of a submap, grid beyond "
                  "submaps.max_grid_side_length: ",
                  CountAndPercent(statistics.num_nodes_beyond_max_submap_side,
                                  statistics.num_nodes),
                  "\n");
  if (statistics.num_scans_fused > 0) {
    // Where this is large the map can be stretched or shrunk along corridors:
    // nothing but the motion prediction said how far the robot went.
    absl::StrAppend(
        &out,
        "  scans whose match fixed one direction only, the motion prediction "
        "the other (prediction_fusion.degenerate_curvature): ",
        CountAndPercent(statistics.num_scans_prediction_only,
                        statistics.num_scans_fused),
        " of ", statistics.num_scans_fused, " fused, longest run ",
        absl::StrFormat("%.1f", statistics.longest_prediction_only_seconds),
        " s\n");
  }
  if (statistics.num_scans_refined > 0) {
    // Thermal odometry (thermal.odometry) fixed these along the corridor.
    absl::StrAppend(
        &out,
        "  scans whose match fixed one direction only, the walls' thermal "
        "texture the other (thermal.odometry): ",
        CountAndPercent(statistics.num_scans_refined,
                        statistics.num_scans_fused),
        " of ", statistics.num_scans_fused, " fused\n");
  }
  if (statistics.num_scan_to_scans_searches > 0) {
    absl::StrAppend(
        &out,
        "  scans matched poorly against the last scans, searched wide "
        "(scan_to_scans_matcher.trigger_score): ",
        CountAndPercent(statistics.num_scan_to_scans_searches,
                        statistics.num_scans),
        ", again against more scans "
        "(scan_to_scans_matcher.num_fallback_reference_scans): ",
        CountAndPercent(statistics.num_scan_to_scans_fallback_searches,
                        statistics.num_scans),
        ", moved by a search: ",
        CountAndPercent(statistics.num_scan_to_scans_corrections,
                        statistics.num_scans),
        ", kept there, not matched on the submap "
        "(scan_to_scans_matcher.max_rematch_score_loss): ",
        CountAndPercent(statistics.num_scan_to_scans_rematches_rejected,
                        statistics.num_scans),
        "\n");
  }
  if (statistics.num_low_returns > 0) {
    absl::StrAppend(
        &out,
        "  returns low enough to be the floor (imu_gravity.floor_margin): ",
        statistics.num_low_returns, ", not matched, off structures: ",
        CountAndPercent(statistics.num_low_returns_off_structures,
                        statistics.num_low_returns),
        "\n");
  }
  if (statistics.num_matching_points == 0 &&
      statistics.num_inserted_returns == 0) {
    absl::StrAppend(&out, "  static return filter: off\n");
    return out;
  }
  // Only the uses the robot file enabled (matching and/or insertion).
  absl::StrAppend(&out, "  static return filter, unconfirmed (dropped):");
  if (statistics.num_matching_points > 0) {
    absl::StrAppend(&out, " matching points ",
                    CountAndPercent(statistics.num_matching_points_unconfirmed,
                                    statistics.num_matching_points),
                    " of ", statistics.num_matching_points);
  }
  if (statistics.num_inserted_returns > 0) {
    absl::StrAppend(&out, statistics.num_matching_points > 0 ? "," : "",
                    " inserted returns ",
                    CountAndPercent(statistics.num_inserted_returns_unconfirmed,
                                    statistics.num_inserted_returns),
                    " of ", statistics.num_inserted_returns);
  }
  absl::StrAppend(&out, "\n");
  return out;
}

std::string GlobalSlamSummary(
    const mapping::PoseGraph2D::Statistics& statistics) {
  return absl::StrFormat(
      "global SLAM: %d optimisations, %.1f s solving (longest %.1f s), %.1f s "
      "waiting for constraint searches\n"
      "  local SLAM waited %.1f s for global SLAM (queue up to %d nodes)\n",
      statistics.num_optimizations, statistics.total_optimization_seconds,
      statistics.max_optimization_seconds, statistics.total_wait_seconds,
      statistics.total_queue_wait_seconds, statistics.max_queue_length);
}

}  // namespace app
}  // namespace thermal_slam
