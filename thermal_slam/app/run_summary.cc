#include "thermal_slam/app/run_summary.h"

#include <cstdint>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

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

}  // namespace

std::string LocalSlamSummary(
    const mapping::LocalTrajectoryBuilder2D::Statistics& statistics) {
  std::string out = absl::StrCat("local SLAM: ", statistics.num_scans,
                                 " scans, ", statistics.num_nodes, " nodes\n");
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
