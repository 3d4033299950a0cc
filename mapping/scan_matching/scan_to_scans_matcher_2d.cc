#include "mapping/scan_matching/scan_to_scans_matcher_2d.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "absl/strings/str_cat.h"
#include "common/math.h"
#include "common/options_checks.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// The field is cut off where exp(-d^2 / (2 sigma^2)) falls below 1.2 %.
constexpr double kFieldReachInSigmas = 3.;

// One pose of the exhaustive search, by its step indices.
struct Candidate {
  double score;
  int angle_index;
  int x_index;
  int y_index;
};

// Higher score first; ties by index, so that the order never depends on the
// sort's implementation.
bool IsBetter(const Candidate& a, const Candidate& b) {
  if (a.score != b.score) return a.score > b.score;
  return std::tie(a.angle_index, a.x_index, a.y_index) <
         std::tie(b.angle_index, b.x_index, b.y_index);
}

}  // namespace

absl::Status ValidateScanToScansMatcherOptions(
    const proto::ScanToScansMatcherOptions2D& options) {
  const std::string group = "scan_to_scans_matcher.";
  if (options.num_reference_scans() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(group,
                     "num_reference_scans: expected an integer >= 0, "
                     "got ",
                     options.num_reference_scans()));
  }
  if (options.num_reference_scans() == 0) return absl::OkStatus();
  if (absl::Status status = common::FirstError(
          {common::CheckFinite(
               group,
               {{"resolution", options.resolution()},
                {"likelihood_sigma", options.likelihood_sigma()},
                {"linear_search_step", options.linear_search_step()},
                {"angular_search_step", options.angular_search_step()},
                {"min_refinement_step", options.min_refinement_step()},
                {"max_range", options.max_range()}},
               /*positive=*/true),
           common::CheckFinite(
               group,
               {{"linear_search_window", options.linear_search_window()},
                {"angular_search_window", options.angular_search_window()},
                {"trigger_score", options.trigger_score()},
                {"min_score_gain", options.min_score_gain()},
                {"max_rematch_score_loss", options.max_rematch_score_loss()},
                {"min_search_score", options.min_search_score()},
                {"translation_delta_cost_weight",
                 options.translation_delta_cost_weight()},
                {"rotation_delta_cost_weight",
                 options.rotation_delta_cost_weight()},
                {"point_weight_max_range", options.point_weight_max_range()}},
               /*positive=*/false)});
      !status.ok()) {
    return status;
  }
  if (options.num_fallback_reference_scans() != 0 &&
      !(options.num_fallback_reference_scans() >
        options.num_reference_scans())) {
    return absl::InvalidArgumentError(absl::StrCat(
        group,
        "num_fallback_reference_scans: expected 0 (no second search) or more "
        "than num_reference_scans (",
        options.num_reference_scans(), "), got ",
        options.num_fallback_reference_scans()));
  }
  if (options.num_refined_candidates() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        group, "num_refined_candidates: expected an integer >= 1, got ",
        options.num_refined_candidates()));
  }
  return absl::OkStatus();
}

ScanToScansMatcher2D::ScanToScansMatcher2D(
    const proto::ScanToScansMatcherOptions2D& options)
    : options_(options) {
  const absl::Status status = ValidateScanToScansMatcherOptions(options);
  CHECK(status.ok()) << status;
  CHECK_GT(options.num_reference_scans(), 0);
}

void ScanToScansMatcher2D::AddReferenceScan(
    const common::Rigid2d& pose, const sensor::PointCloud& points_in_local) {
  Reference reference{pose, {}};
  const double max_range_squared = options_.max_range() * options_.max_range();
  for (const Eigen::Vector3f& point : points_in_local) {
    if ((point.head<2>().cast<double>() - pose.translation()).squaredNorm() <=
        max_range_squared) {
      reference.points.push_back(point);
    }
  }
  references_.push_back(std::move(reference));
  while (static_cast<int>(references_.size()) >
         std::max(options_.num_reference_scans(),
                  options_.num_fallback_reference_scans())) {
    references_.pop_front();
  }
  use_fallback_references_ = false;
  field_is_current_ = false;
}

bool ScanToScansMatcher2D::UseFallbackReferences() {
  if (use_fallback_references_ ||
      static_cast<int>(references_.size()) <= options_.num_reference_scans()) {
    return false;
  }
  use_fallback_references_ = true;
  field_is_current_ = false;
  return true;
}

int ScanToScansMatcher2D::NumReferencesInUse() const {
  return std::min(use_fallback_references_
                      ? options_.num_fallback_reference_scans()
                      : options_.num_reference_scans(),
                  static_cast<int>(references_.size()));
}

namespace {

// The cell of 'coordinate' along one axis of a grid starting at 'origin' with
// 'size' cells, or -1 off the grid.
int CellIndex(const double coordinate, const double origin, const int size,
              const double inverse_resolution) {
  const int index =
      static_cast<int>(std::floor((coordinate - origin) * inverse_resolution));
  return index >= 0 && index < size ? index : -1;
}

}  // namespace

int ScanToScansMatcher2D::Field::Column(const double x,
                                        const double inverse_resolution) const {
  return CellIndex(x, origin.x(), width, inverse_resolution);
}

int ScanToScansMatcher2D::Field::Row(const double y,
                                     const double inverse_resolution) const {
  return CellIndex(y, origin.y(), height, inverse_resolution);
}

float ScanToScansMatcher2D::Field::At(const double x, const double y,
                                      const double inverse_resolution) const {
  const int i = Column(x, inverse_resolution);
  const int j = Row(y, inverse_resolution);
  if (i < 0 || j < 0) return 0.f;
  return values[static_cast<size_t>(j) * width + i];
}

const ScanToScansMatcher2D::Field& ScanToScansMatcher2D::GetField() const {
  CHECK(!references_.empty());
  if (field_is_current_) return field_;
  const double resolution = options_.resolution();
  const double sigma = options_.likelihood_sigma();
  const double reach = kFieldReachInSigmas * sigma;
  const int reach_in_cells = static_cast<int>(std::ceil(reach / resolution));
  // The square the scan's points can reach from anywhere in the window.
  const Eigen::Vector2d center = references_.back().pose.translation();
  const auto first_in_use = references_.end() - NumReferencesInUse();
  const Eigen::Vector2d half_side = Eigen::Vector2d::Constant(
      options_.max_range() + options_.linear_search_window());
  Eigen::Vector2d low = center + half_side;
  Eigen::Vector2d high = center - half_side;
  for (auto reference = first_in_use; reference != references_.end();
       ++reference) {
    for (const Eigen::Vector3f& point : reference->points) {
      low = low.cwiseMin(point.head<2>().cast<double>());
      high = high.cwiseMax(point.head<2>().cast<double>());
    }
  }
  low = low.cwiseMax(center - half_side) - Eigen::Vector2d::Constant(reach);
  high = high.cwiseMin(center + half_side) + Eigen::Vector2d::Constant(reach);
  // The last field's storage is reused: one allocation, not one per node.
  Field& field = field_;
  field.origin = low;
  field.width = 0;
  field.height = 0;
  if ((high - low).minCoeff() > 0.) {
    field.width =
        static_cast<int>(std::ceil((high.x() - low.x()) / resolution));
    field.height =
        static_cast<int>(std::ceil((high.y() - low.y()) / resolution));
  }
  field.values.assign(static_cast<size_t>(field.width) * field.height, 0.f);
  const double inverse_two_sigma_squared = 1. / (2. * sigma * sigma);
  // exp(-(dx^2 + dy^2) k) = exp(-dx^2 k) exp(-dy^2 k): 2 (2 r + 1) exponentials
  // per point instead of (2 r + 1)^2.
  std::vector<double> along_x(2 * reach_in_cells + 1);
  std::vector<double> along_y(2 * reach_in_cells + 1);
  const auto weights = [&](const double coordinate, const double origin,
                           const int center_cell, std::vector<double>* out) {
    for (int d = -reach_in_cells; d <= reach_in_cells; ++d) {
      const double offset =
          origin + (center_cell + d + 0.5) * resolution - coordinate;
      (*out)[d + reach_in_cells] =
          std::exp(-offset * offset * inverse_two_sigma_squared);
    }
  };
  for (auto reference = first_in_use; reference != references_.end();
       ++reference) {
    for (const Eigen::Vector3f& point : reference->points) {
      const Eigen::Vector2d hit = point.head<2>().cast<double>();
      const int ci = static_cast<int>(
          std::floor((hit.x() - field.origin.x()) / resolution));
      const int cj = static_cast<int>(
          std::floor((hit.y() - field.origin.y()) / resolution));
      weights(hit.x(), field.origin.x(), ci, &along_x);
      weights(hit.y(), field.origin.y(), cj, &along_y);
      for (int j = std::max(0, cj - reach_in_cells);
           j <= std::min(field.height - 1, cj + reach_in_cells); ++j) {
        const double weight_y = along_y[j - cj + reach_in_cells];
        float* const row = &field.values[static_cast<size_t>(j) * field.width];
        for (int i = std::max(0, ci - reach_in_cells);
             i <= std::min(field.width - 1, ci + reach_in_cells); ++i) {
          row[i] = std::max(
              row[i],
              static_cast<float>(along_x[i - ci + reach_in_cells] * weight_y));
        }
      }
    }
  }
  field_is_current_ = true;
  return field_;
}

double ScanToScansMatcher2D::ScoreOn(const Field& field,
                                     const common::Rigid2d& pose,
                                     const WeightedPoints& points) const {
  if (points.points.empty()) return 0.;
  const double inverse_resolution = 1. / options_.resolution();
  double sum = 0.;
  for (size_t k = 0; k < points.points.size(); ++k) {
    const Eigen::Vector2d in_local = pose * points.points[k];
    sum += points.weights[k] *
           field.At(in_local.x(), in_local.y(), inverse_resolution);
  }
  return sum / points.total_weight;
}

ScanToScansMatcher2D::WeightedPoints ScanToScansMatcher2D::PointsToScore(
    const sensor::PointCloud& point_cloud) const {
  const double max_range = options_.max_range();
  const double weight_max_range = options_.point_weight_max_range();
  WeightedPoints result;
  result.points.reserve(point_cloud.size());
  result.weights.reserve(point_cloud.size());
  for (const Eigen::Vector3f& point : point_cloud) {
    const Eigen::Vector2d xy = point.head<2>().cast<double>();
    if (xy.squaredNorm() > max_range * max_range) continue;
    const double weight =
        weight_max_range > 0. ? std::min(xy.norm(), weight_max_range) : 1.;
    // A point at the origin weighs nothing and would only divide by zero.
    if (!(weight > 0.)) continue;
    result.points.push_back(xy);
    result.weights.push_back(weight);
    result.total_weight += weight;
  }
  return result;
}

double ScanToScansMatcher2D::Score(
    const common::Rigid2d& pose, const sensor::PointCloud& point_cloud) const {
  return ScoreOn(GetField(), pose, PointsToScore(point_cloud));
}

double ScanToScansMatcher2D::MotionWeight(const common::Rigid2d& pose) const {
  CHECK(!references_.empty());
  const common::Rigid2d& center = references_.back().pose;
  const double angle = common::NormalizeAngleDifference(
      pose.rotation().angle() - center.rotation().angle());
  return std::exp(
      -(options_.translation_delta_cost_weight() *
            (pose.translation() - center.translation()).squaredNorm() +
        options_.rotation_delta_cost_weight() * angle * angle));
}

double ScanToScansMatcher2D::Refine(const Field& field,
                                    const WeightedPoints& points, double score,
                                    common::Rigid2d* const pose) const {
  double linear_step = 0.5 * options_.linear_search_step();
  double angular_step = 0.5 * options_.angular_search_step();
  // The ascent ends: the raw score takes finitely many values (one per cell
  // and point), it is 0 off the bounded field, and the motion weight only
  // falls away from the last pose; so a strict ascent on the lattice of
  // steps visits finitely many poses at each step size.
  while (linear_step >= options_.min_refinement_step()) {
    bool improved = false;
    const Eigen::Vector3d moves[] = {
        {linear_step, 0., 0.},  {-linear_step, 0., 0.},
        {0., linear_step, 0.},  {0., -linear_step, 0.},
        {0., 0., angular_step}, {0., 0., -angular_step}};
    for (const Eigen::Vector3d& move : moves) {
      const common::Rigid2d candidate(pose->translation() + move.head<2>(),
                                      pose->rotation().angle() + move.z());
      const double candidate_score =
          ScoreOn(field, candidate, points) * MotionWeight(candidate);
      if (candidate_score > score) {
        score = candidate_score;
        *pose = candidate;
        improved = true;
      }
    }
    if (!improved) {
      linear_step *= 0.5;
      angular_step *= 0.5;
    }
  }
  return score;
}

double ScanToScansMatcher2D::Match(const sensor::PointCloud& point_cloud,
                                   common::Rigid2d* const pose) const {
  const Field& field = GetField();
  const WeightedPoints weighted = PointsToScore(point_cloud);
  const std::vector<Eigen::Vector2d>& points = weighted.points;
  const std::vector<double>& weights = weighted.weights;
  const common::Rigid2d& center = references_.back().pose;
  const double inverse_resolution = 1. / options_.resolution();
  const int num_linear = static_cast<int>(std::floor(
      options_.linear_search_window() / options_.linear_search_step()));
  const int num_angular = static_cast<int>(std::floor(
      options_.angular_search_window() / options_.angular_search_step()));
  const size_t num_kept =
      static_cast<size_t>(options_.num_refined_candidates());
  // The best num_kept candidates, worst first (a heap on IsBetter).
  std::vector<Candidate> best;
  const size_t num_points = points.size();
  const int num_offsets = 2 * num_linear + 1;
  std::vector<Eigen::Vector2d> rotated(num_points);
  // Per offset and point: the field column / row offset of the point, or -1
  // off the field (as Field::At finds them, so that scores are the same).
  std::vector<int> columns(num_offsets * num_points);
  std::vector<int> row_offsets(num_offsets * num_points);
  for (int a = -num_angular; a <= num_angular; ++a) {
    const Eigen::Rotation2Dd rotation(center.rotation().angle() +
                                      a * options_.angular_search_step());
    const double rotation_cost =
        options_.rotation_delta_cost_weight() *
        common::Pow2(a * options_.angular_search_step());
    for (size_t k = 0; k < num_points; ++k) {
      rotated[k] = rotation * points[k];
    }
    for (int offset = 0; offset < num_offsets; ++offset) {
      const double step = (offset - num_linear) * options_.linear_search_step();
      const double x = center.translation().x() + step;
      const double y = center.translation().y() + step;
      for (size_t k = 0; k < num_points; ++k) {
        columns[offset * num_points + k] =
            field.Column(x + rotated[k].x(), inverse_resolution);
        const int row = field.Row(y + rotated[k].y(), inverse_resolution);
        row_offsets[offset * num_points + k] = row < 0 ? -1 : row * field.width;
      }
    }
    for (int xi = -num_linear; xi <= num_linear; ++xi) {
      const int* const column = &columns[(xi + num_linear) * num_points];
      for (int yi = -num_linear; yi <= num_linear; ++yi) {
        const int* const row_offset =
            &row_offsets[(yi + num_linear) * num_points];
        double sum = 0.;
        for (size_t k = 0; k < num_points; ++k) {
          if (column[k] >= 0 && row_offset[k] >= 0) {
            sum += weights[k] * field.values[row_offset[k] + column[k]];
          }
        }
        const double linear_squared = (xi * xi + yi * yi) *
                                      options_.linear_search_step() *
                                      options_.linear_search_step();
        const Candidate candidate{
            (num_points == 0 ? 0. : sum / weighted.total_weight) *
                std::exp(-(options_.translation_delta_cost_weight() *
                               linear_squared +
                           rotation_cost)),
            a, xi, yi};
        if (best.size() < num_kept) {
          best.push_back(candidate);
          std::push_heap(best.begin(), best.end(), IsBetter);
        } else if (IsBetter(candidate, best.front())) {
          std::pop_heap(best.begin(), best.end(), IsBetter);
          best.back() = candidate;
          std::push_heap(best.begin(), best.end(), IsBetter);
        }
      }
    }
  }
  std::sort(best.begin(), best.end(), IsBetter);
  double best_score = -1.;
  for (const Candidate& candidate : best) {
    common::Rigid2d refined(
        center.translation() +
            Eigen::Vector2d(candidate.x_index, candidate.y_index) *
                options_.linear_search_step(),
        center.rotation().angle() +
            candidate.angle_index * options_.angular_search_step());
    const double score = Refine(field, weighted, candidate.score, &refined);
    if (score > best_score) {
      best_score = score;
      *pose = refined;
    }
  }
  return best_score;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
