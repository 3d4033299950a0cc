#include "thermal_slam/app/evaluate_command.h"

#include <iostream>

#include "absl/strings/str_format.h"
#include "common/math.h"
#include "gflags/gflags.h"
#include "io/relations_file.h"
#include "io/tum_trajectory.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"

DEFINE_string(estimate, "",
              "evaluate relations|ate: the estimated trajectory (TUM file).");
DEFINE_string(trajectory, "",
              "evaluate (flag form): the estimated trajectory (TUM file); the "
              "same as --estimate.");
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

constexpr char kUsage[] =
    "evaluate: usage\n"
    "  thermal_slam evaluate relations --estimate=OUT/trajectory.tum "
    "--relations=FILE\n"
    "  thermal_slam evaluate ate --estimate=OUT/trajectory.tum "
    "--ground_truth=GT.tum\n"
    "  thermal_slam evaluate --trajectory=FILE [--ground_truth=FILE] "
    "[--relations=FILE]\n";

// One line: mean +- std first (the figures papers quote), then the rest.
void Print(const std::string& name, const evaluation::ErrorStatistics& s,
           double scale, const std::string& unit) {
  std::cout << absl::StrFormat(
      "%-26s n=%d  mean %.4f +- %.4f %s  (rmse %.4f  median %.4f  max "
      "%.4f)\n",
      name, s.count, scale * s.mean, scale * s.standard_deviation, unit,
      scale * s.rmse, scale * s.median, scale * s.max);
}

int EvaluateAte(const std::vector<io::TimedPose>& estimate,
                const std::string& ground_truth_file) {
  const absl::StatusOr<std::vector<io::TimedPose>> truth =
      io::ReadTumTrajectory(ground_truth_file);
  if (!truth.ok()) {
    std::cerr << truth.status().message() << "\n";
    return 1;
  }
  const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
      estimate, *truth, FLAGS_max_interpolation_gap_s);
  if (!ate.ok()) {
    std::cerr << "evaluate: " << ate.status().message() << "\n";
    return 1;
  }
  const double deg = common::RadToDeg(1.);
  Print("ATE |translation|", ate->translation, 1., "m");
  Print("ATE |rotation|", ate->rotation, deg, "deg");
  Print("ATE translation^2", ate->squared_translation, 1., "m^2");
  Print("ATE rotation^2", ate->squared_rotation, deg * deg, "deg^2");
  return 0;
}

int EvaluateRelations(const std::vector<io::TimedPose>& estimate,
                      const std::string& relations_file) {
  const auto relations = io::ReadRelationsFile(relations_file);
  if (!relations.ok()) {
    std::cerr << relations.status().message() << "\n";
    return 1;
  }
  const auto error = evaluation::ComputeRelationsError(
      estimate, *relations, FLAGS_max_time_difference_s);
  if (!error.ok()) {
    std::cerr << "evaluate: " << relations_file << ": "
              << error.status().message() << "\n";
    return 1;
  }
  const double deg = common::RadToDeg(1.);
  Print("relations |translation|", error->translation, 1., "m");
  Print("relations |rotation|", error->rotation, deg, "deg");
  Print("relations translation^2", error->squared_translation, 1., "m^2");
  Print("relations rotation^2", error->squared_rotation, deg * deg, "deg^2");
  std::cout << "relations without a matching pose: "
            << error->num_relations_unmatched << "\n";
  return 0;
}

}  // namespace

int RunEvaluateCommand(const std::vector<std::string>& arguments) {
  if (arguments.size() > 1) {
    std::cerr << "evaluate: one metric at a time, got " << arguments.size()
              << " words\n"
              << kUsage;
    return 1;
  }
  if (!FLAGS_estimate.empty() && !FLAGS_trajectory.empty() &&
      FLAGS_estimate != FLAGS_trajectory) {
    std::cerr << "evaluate: --estimate and --trajectory name different files "
                 "(give one)\n";
    return 1;
  }
  const std::string estimate_file =
      FLAGS_estimate.empty() ? FLAGS_trajectory : FLAGS_estimate;
  const std::string metric = arguments.empty() ? "" : arguments.front();
  bool ate = false;
  bool relations = false;
  if (metric == "relations") {
    relations = true;
    if (FLAGS_relations.empty()) {
      std::cerr << "evaluate relations: --relations=FILE is required\n"
                << kUsage;
      return 1;
    }
  } else if (metric == "ate") {
    ate = true;
    if (FLAGS_ground_truth.empty()) {
      std::cerr << "evaluate ate: --ground_truth=FILE is required\n" << kUsage;
      return 1;
    }
  } else if (metric.empty()) {
    ate = !FLAGS_ground_truth.empty();
    relations = !FLAGS_relations.empty();
    if (!ate && !relations) {
      std::cerr << "evaluate: give --ground_truth=FILE and/or "
                   "--relations=FILE\n"
                << kUsage;
      return 1;
    }
  } else {
    std::cerr << "evaluate: unknown metric '" << metric
              << "' (expected 'relations' or 'ate')\n"
              << kUsage;
    return 1;
  }
  if (estimate_file.empty()) {
    std::cerr << "evaluate: --estimate=FILE is required\n" << kUsage;
    return 1;
  }
  const absl::StatusOr<std::vector<io::TimedPose>> estimate =
      io::ReadTumTrajectory(estimate_file);
  if (!estimate.ok()) {
    std::cerr << estimate.status().message() << "\n";
    return 1;
  }
  if (ate) {
    const int status = EvaluateAte(*estimate, FLAGS_ground_truth);
    if (status != 0) return status;
  }
  if (relations) return EvaluateRelations(*estimate, FLAGS_relations);
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
