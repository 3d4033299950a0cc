#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_FRAME_OFFSETS_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_FRAME_OFFSETS_H_

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace thermal {

// What the frame offsets did to the overlaps they were estimated from.
struct FrameOffsetStatistics {
  int num_frames = 0;
  // Frames that share at least one wall cell with another frame.
  int num_linked_frames = 0;
  // (cell, frame) means of the sampled overlap cells.
  int64_t num_samples = 0;
  // RMS of a frame's mean in a cell minus the cell's mean over its frames
  // (degC), before and after the offsets: the disagreement between views.
  double rms_before = 0.;
  double rms_after = 0.;
  // The largest |offset| and the largest change between consecutive frames.
  double max_abs_offset = 0.;
  double max_step = 0.;
};

// Radiometric consistency inside the map, the way panorama stitching
// compensates exposure (Brown & Lowe, IJCV 2007, sec. 6): a wall point seen
// in many frames must read the same in each, so the overlaps of the frames
// give each frame an additive offset (a camera's drift and flat-field steps
// move all of a frame's pixels together).
//
// Model: frame i reads T_c + b_i at wall cell c (voxel_size cells of the
// walls, a deterministic 1-in-kCellSampling subset of them). The wall's
// temperature is held constant within a time window only (concrete warms as it
// cures), so a cell is split into windows of kConstantTemperatureWindow, in two
// staggered sets so that frames across a window edge stay linked. Minimising
//   sum_c sum_{i in c} (y_ic - b_i - T_c)^2 / (sigma^2 K)
//     + sum_i (b_{i+1} - b_i)^2 / (q^2 dt_i)
// over T_c and b (T_c eliminated in closed form per cell, the normal
// equations solved with a sparse Cholesky factorisation) gives the offsets;
// K samples of a frame share one error (they are not independent), and the
// second term is a random-walk prior (q per sqrt(s), robust: see Solve) that
// keeps the offsets smooth where the overlaps say little. Overlaps fix the
// offsets up to a common constant, which is chosen so that the offsets have
// mean zero: the map's mean temperature stays the camera's, and an absolute
// reference comes from contact probes (reference_temperatures.h).
//
// Clouds must be added in time order; cells whose windows have ended are
// reduced into the normal equations as the clouds come, so memory grows with
// the frames' overlaps, not with their points.
class FrameOffsetEstimator {
 public:
  using Voxel = std::array<int32_t, 3>;

  // 'voxel_size' (m) and 'reference_range' (m) as the thermal map's
  // (ThermalMapOptions): a sample weighs as the map weighs it. Only samples
  // in 'wall_voxels' (voxel indices, floor(position / voxel_size)) count.
  FrameOffsetEstimator(double voxel_size, double reference_range,
                       absl::flat_hash_set<Voxel> wall_voxels);

  // The cloud of the next frame, placed at 'map_from_node'.
  void AddCloud(const ThermalCloud& cloud,
                const common::Rigid3d& map_from_node);

  // The offset (degC) of each added frame, in the order added: subtract it
  // from the frame's readings. All zero when no two frames overlap.
  std::vector<double> Solve(FrameOffsetStatistics* statistics = nullptr);

 private:
  struct Sample {
    int32_t frame;
    float weight;
    float weighted_temperature;
  };
  using CellKey = std::pair<Voxel, int64_t>;
  using Cells = absl::flat_hash_map<CellKey, std::vector<Sample>>;

  void AddSample(const CellKey& key, float weight, float temperature);
  // Reduces the cells of the windows ending before 'time' (all if max).
  void ReduceWindowsBefore(double time);
  void ReduceCell(const std::vector<Sample>& samples);
  // The offsets (mean zero) for the random walk's increments weighted by
  // 'prior_weights' (1 / degC^2); empty if the factorisation failed.
  Eigen::VectorXd SolveNormalEquations(
      const std::vector<double>& prior_weights) const;
  // RMS of the samples' deviations from their cells' means with offsets b.
  double RemainingRms(const Eigen::VectorXd& b) const;

  const double inverse_voxel_;
  const double reference_range_;
  const absl::flat_hash_set<Voxel> wall_voxels_;
  int32_t num_frames_ = 0;
  std::vector<double> frame_times_;  // s since the first frame
  std::optional<common::Time> first_time_;
  // Open windows, by their end in half windows (even: the first set, odd:
  // the staggered one), to their cells.
  std::map<int64_t, Cells> windows_;
  // Normal equations: diagonal, off-diagonal (i < j) and right-hand side.
  std::vector<double> diagonal_;
  absl::flat_hash_map<int64_t, double> off_diagonal_;
  std::vector<double> rhs_;
  // The samples' squared deviations from their cells' means, summed, and
  // their number: the statistics' 'before' (the 'after' follows from the
  // normal equations).
  double sum_squared_deviations_ = 0.;
  int64_t num_samples_ = 0;
  std::vector<char> linked_;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_FRAME_OFFSETS_H_
