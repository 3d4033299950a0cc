#include "thermal_slam/app/evaluate_command.h"

#include <iostream>

#include "absl/strings/str_format.h"
#include "common/math.h"
#include "gflags/gflags.h"
#include "io/relations_file.h"
#include "io/tum_trajectory.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"

DEFINE_string(trajectory, "", "evaluate: the estimated trajectory (TUM file).");
DEFINE_string(
    ground_truth, "",
    "evaluate: ground-truth trajectory (TUM) for the absolute trajectory "
    "error after rigid alignment.");
DEFINE_string(relations, "",
              "evaluate: ground-truth relations `t1 t2 x y z roll pitch yaw` "
              "(Kuemmerle et al. 2009) for the relations metric.");
DEFINE_double(
    max_time_difference_s, 0.001,
    "evaluate: a relation's stamps must match an estimated pose within "
    "this.");
DEFINE_double(max_interpolation_gap_s, 0.1,
              "evaluate: ground-truth poses farther apart than this are not "
              "interpolated between.");

namespace thermal_slam {
namespace app {
namespace {

void Print(const std::string& name, const evaluation::ErrorStatistics& s,
           double scale, const std::string& unit) {
  std::cout << absl::StrFormat(
      "%-28s n=%d  mean %.4f  std %.4f  rmse %.4f  median %.4f  max %.4f %s\n",
      name, s.count, scale * s.mean, scale * s.standard_deviation,
      scale * s.rmse, scale * s.median, scale * s.max, unit);
}

}  // namespace

int RunEvaluateCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty() || FLAGS_trajectory.empty() ||
      (FLAGS_ground_truth.empty() && FLAGS_relations.empty())) {
    std::cerr
        << "evaluate: give --trajectory=FILE and --ground_truth=FILE and/or "
           "--relations=FILE\n";
    return 1;
  }
  const absl::StatusOr<std::vector<io::TimedPose>> estimate =
      io::ReadTumTrajectory(FLAGS_trajectory);
  if (!estimate.ok()) {
    std::cerr << estimate.status().message() << "\n";
    return 1;
  }
  if (!FLAGS_ground_truth.empty()) {
    const absl::StatusOr<std::vector<io::TimedPose>> truth =
        io::ReadTumTrajectory(FLAGS_ground_truth);
    if (!truth.ok()) {
      std::cerr << truth.status().message() << "\n";
      return 1;
    }
    const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
        *estimate, *truth, FLAGS_max_interpolation_gap_s);
    if (!ate.ok()) {
      std::cerr << "evaluate: " << ate.status().message() << "\n";
      return 1;
    }
    Print("ATE translation", ate->translation, 1., "m");
    Print("ATE rotation", ate->rotation, common::RadToDeg(1.), "deg");
  }
  if (!FLAGS_relations.empty()) {
    const auto relations = io::ReadRelationsFile(FLAGS_relations);
    if (!relations.ok()) {
      std::cerr << relations.status().message() << "\n";
      return 1;
    }
    const auto error = evaluation::ComputeRelationsError(
        *estimate, *relations, FLAGS_max_time_difference_s);
    if (!error.ok()) {
      std::cerr << "evaluate: " << error.status().message() << "\n";
      return 1;
    }
    Print("relations |translation|", error->translation, 1., "m");
    Print("relations |rotation|", error->rotation, common::RadToDeg(1.), "deg");
    Print("relations translation^2", error->squared_translation, 1., "m^2");
    Print("relations rotation^2", error->squared_rotation,
          common::Pow2(common::RadToDeg(1.)), "deg^2");
    std::cout << "relations without a matching pose: "
              << error->num_relations_unmatched << "\n";
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
