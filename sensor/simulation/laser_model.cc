#include "sensor/simulation/laser_model.h"

#include <cmath>
#include <limits>

#include "common/math.h"
#include "sensor/simulation/parallel_for.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

LaserScan ToLaserScan(const SimulatedLaserScan& scan) {
  LaserScan result;
  result.time = scan.time;
  result.frame_id = scan.frame_id;
  result.num_beams = static_cast<int>(scan.ranges.size());
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float range = scan.ranges[i];
    if (!std::isfinite(range) || range < scan.range_min ||
        range > scan.range_max) {
      continue;
    }
    result.beams.push_back(
        LaserBeam{scan.angle_min + static_cast<float>(i) * scan.angle_increment,
                  range, 0.f, static_cast<float>(i) * scan.time_increment});
  }
  return result;
}

LaserModel::LaserModel(const proto::SimLaserOptions& options,
                       const Scene* scene, const Trajectory* trajectory)
    : options_(options), scene_(scene), trajectory_(trajectory) {
  angle_increment_ = common::DegToRad(options.angle_max_degrees() -
                                      options.angle_min_degrees()) /
                     (options.num_beams() - 1);
  // One revolution per scan: a beam takes the time the mirror needs to turn by
  // one angle increment.
  time_increment_ = angle_increment_ / (2. * common::kPi * options.rate_hz());
}

SimulatedLaserScan LaserModel::Scan(common::Time run_start, double elapsed,
                                    std::mt19937_64* random,
                                    common::ThreadPool* pool) const {
  SimulatedLaserScan scan;
  scan.time = run_start + common::FromSeconds(elapsed);
  scan.frame_id = options_.frame_id();
  scan.angle_min =
      static_cast<float>(common::DegToRad(options_.angle_min_degrees()));
  scan.angle_max =
      static_cast<float>(common::DegToRad(options_.angle_max_degrees()));
  scan.angle_increment = static_cast<float>(angle_increment_);
  scan.time_increment = static_cast<float>(time_increment_);
  scan.scan_time = static_cast<float>(1. / options_.rate_hz());
  scan.range_min = static_cast<float>(options_.min_range());
  scan.range_max = static_cast<float>(options_.max_range());
  scan.ranges.resize(options_.num_beams());
  std::uniform_real_distribution<double> uniform(0., 1.);
  std::normal_distribution<double> noise(0., 1.);
  const double angle_min = common::DegToRad(options_.angle_min_degrees());
  const int n = options_.num_beams();
  // Three draws per beam in beam order, so one beam's outcome never shifts the
  // random stream of the next and the scan does not depend on the threads.
  std::vector<char> dropout(n), glass_returns(n);
  std::vector<double> range_noise(n);
  for (int i = 0; i < n; ++i) {
    dropout[i] = uniform(*random) < options_.dropout_probability();
    glass_returns[i] = uniform(*random) < options_.glass_return_probability();
    range_noise[i] = options_.range_noise_stddev() * noise(*random);
  }
  ParallelFor(pool, n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const common::Rigid3d world_from_laser =
          trajectory_->WorldFromLaser(elapsed + i * time_increment_);
      const double angle = angle_min + i * angle_increment_;
      const Eigen::Vector3d direction =
          world_from_laser.rotation() *
          Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.);
      const std::optional<RayHit> hit = scene_->CastRay(
          world_from_laser.translation(), direction, options_.max_range(),
          /*through_glass=*/!glass_returns[i]);
      float range;
      if (dropout[i]) {
        range = std::numeric_limits<float>::quiet_NaN();
      } else if (!hit.has_value()) {
        range = std::numeric_limits<float>::infinity();
      } else {
        const double measured = hit->distance + range_noise[i];
        if (measured > options_.max_range()) {
          range = std::numeric_limits<float>::infinity();
        } else if (measured < options_.min_range()) {
          range = -std::numeric_limits<float>::infinity();
        } else {
          range = static_cast<float>(measured);
        }
      }
      scan.ranges[i] = range;
    }
  });
  return scan;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
