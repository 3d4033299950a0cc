#include "thermal_slam/thermal/frame_offsets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "Eigen/SparseCholesky"
#include "Eigen/SparseCore"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {
namespace {

// One voxel in kCellSampling takes part (chosen by its key, so the same
// voxels in every frame): a frame's offset needs a few hundred overlap cells,
// and a frame holds thousands of wall points.
constexpr uint32_t kCellSampling = 8;
// The wall's temperature is taken as constant within this window (s):
// concrete at its hydration peak warms by 1-2 degC per hour, 0.1-0.2 degC in
// the window, about the map's noise.
constexpr double kConstantTemperatureWindow = 300.;
// A cell's mean in one frame disagrees with its other views by this much
// (degC) from registration and texture: the per-point std of an ideal
// camera's fused map.
constexpr double kSampleNoise = 0.2;
// But the samples of one frame share their errors (the frame's pose and
// stamp, its pixels' footprint and place in the image): about this many of
// them, a wall column's worth, carry one independent error. Counted as
// independent, thousands of samples per frame would make a chain of frames
// follow every shared view-dependent error (on an ideal camera, offsets of
// 0.2 degC appear in turns).
constexpr double kSamplesPerIndependentError = 30.;
// The camera's offset wanders by this much per sqrt(s) (degC): 0.25 degC in
// 10 min, the drift of a Lepton-class camera as its housing warms; a
// flat-field step is taken up within seconds by the overlaps.
constexpr double kOffsetRandomWalk = 0.01;
// A step of the random walk larger than kHuberScale of its sigmas counts
// linearly (Huber): a flat-field step; solved in kHuberIterations.
constexpr double kHuberScale = 1.;
constexpr int kHuberIterations = 10;
// Frames closer in time than this (s) are taken as this far apart.
constexpr double kMinFrameInterval = 1e-3;
// The offsets' common constant is fixed afterwards (mean zero); this tiny
// pull towards zero only makes the normal equations definite.
constexpr double kGaugeWeight = 1e-9;

// The weight (1 / degC^2) of one frame's mean in one cell.
double SampleInformation() {
  return 1. / (kSampleNoise * kSampleNoise * kSamplesPerIndependentError);
}

int64_t PairKey(int32_t i, int32_t j) {
  return (static_cast<int64_t>(std::min(i, j)) << 32) | std::max(i, j);
}

bool IsSampled(const std::array<int32_t, 3>& voxel) {
  // A fixed integer hash (not absl::Hash, whose seed changes per process):
  // the same voxels are chosen on every run.
  const uint32_t h = static_cast<uint32_t>(voxel[0]) * 73856093u ^
                     static_cast<uint32_t>(voxel[1]) * 19349663u ^
                     static_cast<uint32_t>(voxel[2]) * 83492791u;
  return (h >> 7) % kCellSampling == 0;
}

}  // namespace

FrameOffsetEstimator::FrameOffsetEstimator(
    const double voxel_size, const double reference_range,
    absl::flat_hash_set<Voxel> wall_voxels)
    : inverse_voxel_(1. / voxel_size),
      reference_range_(reference_range),
      wall_voxels_(std::move(wall_voxels)) {}

void FrameOffsetEstimator::AddCloud(const ThermalCloud& cloud,
                                    const common::Rigid3d& map_from_node) {
  if (!first_time_.has_value()) first_time_ = cloud.image_time;
  const double time = common::ToSeconds(cloud.image_time - *first_time_);
  ReduceWindowsBefore(time);
  frame_times_.push_back(time);
  diagonal_.push_back(0.);
  rhs_.push_back(0.);
  linked_.push_back(0);
  ++num_frames_;
  // The two windows (one of each staggered set) that hold this frame, each
  // named by its end in half windows: the first set ends at whole windows,
  // the staggered one half a window off.
  const int64_t first_set =
      2 * static_cast<int64_t>(std::floor(time / kConstantTemperatureWindow)) +
      2;
  const int64_t second_set = 2 * static_cast<int64_t>(std::floor(
                                     time / kConstantTemperatureWindow + 0.5)) +
                             1;
  const Eigen::Matrix3d rotation = map_from_node.rotation().matrix();
  const Eigen::Vector3d translation = map_from_node.translation();
  for (const ThermalPoint& point : cloud.points) {
    const Eigen::Vector3d p =
        rotation * point.position.cast<double>() + translation;
    const Voxel voxel = VoxelIndex(p, inverse_voxel_);
    if (!IsSampled(voxel) || !wall_voxels_.contains(voxel)) continue;
    // The thermal map's weight (thermal_map.h).
    const double r = point.range / reference_range_;
    const double w = std::cos(point.incidence) / (1. + r * r);
    if (!(w > 0.) || !std::isfinite(point.temperature)) continue;
    AddSample({voxel, first_set}, static_cast<float>(w), point.temperature);
    AddSample({voxel, second_set}, static_cast<float>(w), point.temperature);
  }
}

void FrameOffsetEstimator::AddSample(const CellKey& key, const float weight,
                                     const float temperature) {
  std::vector<Sample>& samples = windows_[key.second][key];
  const int32_t frame = num_frames_ - 1;
  if (samples.empty() || samples.back().frame != frame) {
    samples.push_back({frame, 0.f, 0.f});
  }
  samples.back().weight += weight;
  samples.back().weighted_temperature += weight * temperature;
}

void FrameOffsetEstimator::ReduceWindowsBefore(const double time) {
  while (!windows_.empty()) {
    const double end = 0.5 * static_cast<double>(windows_.begin()->first) *
                       kConstantTemperatureWindow;
    if (end > time) return;
    for (const auto& [key, samples] : windows_.begin()->second) {
      ReduceCell(samples);
    }
    windows_.erase(windows_.begin());
  }
}

void FrameOffsetEstimator::ReduceCell(const std::vector<Sample>& samples) {
  const int m = static_cast<int>(samples.size());
  if (m < 2) return;
  // With T_c eliminated, a cell adds (I - 1 1^T / m) / sigma^2 to the normal
  // equations of its frames' offsets, and (y - mean(y)) / sigma^2 to their
  // right-hand side (each frame's mean in the cell weighs the same).
  std::vector<double> y(m);
  double mean = 0.;
  for (int k = 0; k < m; ++k) {
    y[k] = samples[k].weighted_temperature / samples[k].weight;
    mean += y[k];
  }
  mean /= m;
  const double information = SampleInformation();
  for (int k = 0; k < m; ++k) {
    const int32_t i = samples[k].frame;
    diagonal_[i] += information * (1. - 1. / m);
    rhs_[i] += information * (y[k] - mean);
    linked_[i] = 1;
    sum_squared_deviations_ += (y[k] - mean) * (y[k] - mean);
    for (int l = k + 1; l < m; ++l) {
      off_diagonal_[PairKey(i, samples[l].frame)] -= information / m;
    }
  }
  num_samples_ += m;
}

Eigen::VectorXd FrameOffsetEstimator::SolveNormalEquations(
    const std::vector<double>& prior_weights) const {
  const int n = num_frames_;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(3 * n + 2 * off_diagonal_.size());
  std::vector<double> diagonal = diagonal_;
  for (int i = 0; i + 1 < n; ++i) {
    diagonal[i] += prior_weights[i];
    diagonal[i + 1] += prior_weights[i];
    triplets.emplace_back(i, i + 1, -prior_weights[i]);
    triplets.emplace_back(i + 1, i, -prior_weights[i]);
  }
  for (int i = 0; i < n; ++i) {
    triplets.emplace_back(i, i, diagonal[i] + kGaugeWeight);
  }
  for (const auto& [key, value] : off_diagonal_) {
    const int i = static_cast<int>(key >> 32);
    const int j = static_cast<int>(key & 0xffffffff);
    triplets.emplace_back(i, j, value);
    triplets.emplace_back(j, i, value);
  }
  Eigen::SparseMatrix<double> normal(n, n);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return Eigen::VectorXd();
  Eigen::VectorXd b =
      solver.solve(Eigen::Map<const Eigen::VectorXd>(rhs_.data(), n));
  b.array() -= b.mean();
  return b;
}

double FrameOffsetEstimator::RemainingRms(const Eigen::VectorXd& b) const {
  // The cells' cost at b: sum (y - b)^T M (y - b)
  //   = sum y^T M y - 2 b^T r + b^T N_data b   (N_data, r scaled by the
  // samples' information).
  double quadratic = 0.;
  for (int i = 0; i < num_frames_; ++i) quadratic += diagonal_[i] * b[i] * b[i];
  for (const auto& [key, value] : off_diagonal_) {
    quadratic += 2. * value * b[key >> 32] * b[key & 0xffffffff];
  }
  const double rhs_dot =
      b.dot(Eigen::Map<const Eigen::VectorXd>(rhs_.data(), num_frames_));
  const double cost = sum_squared_deviations_ +
                      (quadratic - 2. * rhs_dot) / SampleInformation();
  return std::sqrt(std::max(0., cost) / num_samples_);
}

std::vector<double> FrameOffsetEstimator::Solve(
    FrameOffsetStatistics* const statistics) {
  ReduceWindowsBefore(std::numeric_limits<double>::infinity());
  const int n = num_frames_;
  std::vector<double> offsets(n, 0.);
  FrameOffsetStatistics stats;
  stats.num_frames = n;
  stats.num_samples = num_samples_;
  for (const char linked : linked_) stats.num_linked_frames += linked;
  if (num_samples_ > 0) {
    stats.rms_before = stats.rms_after =
        std::sqrt(sum_squared_deviations_ / num_samples_);
  }
  if (n >= 2 && stats.num_linked_frames >= 2) {
    // The random walk's increments under a Huber loss, by iteratively
    // reweighted least squares: a flat-field step is one large increment,
    // which a quadratic prior would spread over many frames.
    std::vector<double> random_walk_sigma(n - 1);
    std::vector<double> prior_weights(n - 1);
    for (int i = 0; i + 1 < n; ++i) {
      const double dt = std::max(
          std::abs(frame_times_[i + 1] - frame_times_[i]), kMinFrameInterval);
      random_walk_sigma[i] = kOffsetRandomWalk * std::sqrt(dt);
      prior_weights[i] = 1. / (random_walk_sigma[i] * random_walk_sigma[i]);
    }
    Eigen::VectorXd b;
    for (int iteration = 0; iteration < kHuberIterations; ++iteration) {
      b = SolveNormalEquations(prior_weights);
      if (b.size() != n) break;
      for (int i = 0; i + 1 < n; ++i) {
        const double z = std::abs(b[i + 1] - b[i]) / random_walk_sigma[i];
        prior_weights[i] = std::min(1., kHuberScale / std::max(z, 1e-12)) /
                           (random_walk_sigma[i] * random_walk_sigma[i]);
      }
    }
    if (b.size() == n) {
      stats.rms_after = RemainingRms(b);
      for (int i = 0; i < n; ++i) {
        offsets[i] = b[i];
        stats.max_abs_offset = std::max(stats.max_abs_offset, std::abs(b[i]));
        if (i > 0) {
          stats.max_step = std::max(stats.max_step, std::abs(b[i] - b[i - 1]));
        }
      }
    }
  }
  if (statistics != nullptr) *statistics = stats;
  return offsets;
}

}  // namespace thermal
}  // namespace thermal_slam
