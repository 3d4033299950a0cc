#include "sensor/simulation/simulator.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "sensor/simulation/scenario.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

std::mt19937_64 MakeEngine(uint64_t seed, const std::string& stream) {
  std::vector<uint32_t> words = {static_cast<uint32_t>(seed),
                                 static_cast<uint32_t>(seed >> 32)};
  for (const char c : stream) words.push_back(static_cast<unsigned char>(c));
  std::seed_seq sequence(words.begin(), words.end());
  return std::mt19937_64(sequence);
}

// Stamps of a stream at 'rate_hz' over 'duration_ns': k / rate for every k
// with k / rate < duration, in integer nanoseconds after the start.
class Stream {
 public:
  Stream(double rate_hz, int64_t duration_ns)
      : rate_hz_(rate_hz), duration_ns_(duration_ns) {}
  bool done() const { return Offset() >= duration_ns_; }
  int64_t Offset() const {
    return static_cast<int64_t>(
        std::llround(static_cast<double>(next_) * 1e9 / rate_hz_));
  }
  void Advance() { ++next_; }

 private:
  double rate_hz_;
  int64_t duration_ns_;
  int64_t next_ = 0;
};

// Margin (m) used to tell a face that touches another solid (a hidden joint)
// from a free one.
constexpr double kContactProbe = 0.01;

}  // namespace

Simulator::Simulator(const proto::SimulationOptions& options, uint64_t seed,
                     int num_threads)
    : options_(options),
      seed_(seed),
      pool_(std::make_unique<common::ThreadPool>(num_threads)),
      laser_random_(MakeEngine(seed, "laser")),
      imu_random_(MakeEngine(seed, "imu")),
      camera_random_(MakeEngine(seed, "thermal_camera")) {}

absl::StatusOr<std::unique_ptr<Simulator>> Simulator::Create(
    const proto::SimulationOptions& options, uint64_t seed, int num_threads) {
  const absl::Status valid = ValidateScenario(options);
  if (!valid.ok()) return valid;
  std::unique_ptr<Simulator> simulator(
      new Simulator(options, seed, num_threads));
  const proto::SimulationOptions& o = simulator->options_;
  simulator->start_time_ = common::FromNanoseconds(std::llround(
      (o.start_time_unix_s() + 3600. * o.hours_since_pour()) * 1e9));
  simulator->scene_ = std::make_unique<Scene>(o.site());
  simulator->field_ = std::make_unique<TemperatureField>(
      o, simulator->scene_.get(), o.hours_since_pour());
  absl::StatusOr<Trajectory> trajectory =
      Trajectory::Create(o.trajectory(), &simulator->scene_->floor(),
                         o.laser().height_above_floor());
  if (!trajectory.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "scenario '", o.name(), "': ", trajectory.status().message()));
  }
  simulator->trajectory_ = std::make_unique<Trajectory>(std::move(*trajectory));
  simulator->laser_ = std::make_unique<LaserModel>(
      o.laser(), simulator->scene_.get(), simulator->trajectory_.get());
  simulator->imu_ = std::make_unique<ImuModel>(
      o.imu(), simulator->trajectory_.get(), &simulator->imu_random_);
  simulator->camera_ = std::make_unique<ThermalCameraModel>(
      o.thermal_camera(), simulator->scene_.get(), simulator->field_.get(),
      simulator->trajectory_.get());
  // A stream of its own: the realism never shifts the noise draws.
  std::mt19937_64 realism_random = MakeEngine(seed, "thermal_camera_realism");
  simulator->camera_->DrawFlatFieldSteps(o.duration_s(), &realism_random);
  return simulator;
}

common::Rigid3d Simulator::WorldFromLaser(common::Time time) const {
  return trajectory_->WorldFromLaser(common::ToSeconds(time - start_time_));
}

absl::Status Simulator::Run(SimulationSink* sink) {
  const int64_t duration_ns = std::llround(options_.duration_s() * 1e9);
  Stream ground_truth(options_.ground_truth_rate_hz(), duration_ns);
  Stream imu(options_.imu().rate_hz(), duration_ns);
  Stream laser(options_.laser().rate_hz(), duration_ns);
  Stream camera(options_.thermal_camera().rate_hz(), duration_ns);
  Stream* streams[] = {&ground_truth, &imu, &laser, &camera};
  std::vector<FaceId> faces;
  while (true) {
    Stream* next = nullptr;
    for (Stream* stream : streams) {
      if (stream->done()) continue;
      if (next == nullptr || stream->Offset() < next->Offset()) next = stream;
    }
    if (next == nullptr) break;
    const int64_t offset = next->Offset();
    const common::Time time = start_time_ + common::Duration(offset);
    const double elapsed = static_cast<double>(offset) * 1e-9;
    absl::Status status;
    if (next == &ground_truth) {
      status = sink->OnGroundTruth(time, trajectory_->WorldFromLaser(elapsed));
      ++counts_.ground_truth_poses;
    } else if (next == &imu) {
      status = sink->OnImu(imu_->Measure(start_time_, elapsed, &imu_random_));
      ++counts_.imu_readings;
    } else if (next == &laser) {
      status = sink->OnLaserScan(
          laser_->Scan(start_time_, elapsed, &laser_random_, pool_.get()));
      ++counts_.laser_scans;
    } else {
      const ThermalImage image = camera_->Render(
          start_time_, elapsed, &camera_random_, &faces, pool_.get());
      for (const FaceId& face : faces) {
        if (face.box >= 0) ++face_pixels_[int64_t{face.box} * 6 + face.face];
      }
      status = sink->OnThermalImage(image, camera_->Calibration(time));
      ++counts_.thermal_images;
    }
    if (!status.ok()) return status;
    next->Advance();
  }
  return absl::OkStatus();
}

std::vector<FaceId> Simulator::SeenConcreteFaces() const {
  std::vector<FaceId> faces;
  for (const auto& [key, pixels] : face_pixels_) {
    if (pixels < options_.thermal_camera().min_pixels_for_seen_face()) continue;
    const FaceId face{static_cast<int>(key / 6), static_cast<int>(key % 6)};
    const Box& box = scene_->boxes()[face.box];
    // Vertical faces of walls and columns: what a wall scan can map.
    if (box.material != Material::kConcrete || face.face >= 4) continue;
    faces.push_back(face);
  }
  return faces;
}

std::vector<WallTruthPoint> Simulator::SampleFaces(
    const std::vector<FaceId>& faces, double spacing) const {
  std::vector<WallTruthPoint> points;
  const Floor& floor = scene_->floor();
  for (const FaceId& face : faces) {
    const Box& box = scene_->boxes()[face.box];
    if (face.face >= 4) continue;
    const bool x_face = face.face < 2;
    const double sign = (face.face % 2 == 0) ? -1. : 1.;
    const double half_span = x_face ? box.half_y : box.half_x;
    const Eigen::Vector2d local_normal =
        x_face ? Eigen::Vector2d(sign, 0.) : Eigen::Vector2d(0., sign);
    const Eigen::Vector2d normal = box.ToWorldDirection(local_normal);
    const double z_top = scene_->has_ceiling()
                             ? std::min(box.z_max, scene_->ceiling_height())
                             : box.z_max;
    const double z_bottom = std::max(box.z_min, floor.min_height());
    for (double a = -half_span + 0.5 * spacing; a < half_span; a += spacing) {
      const Eigen::Vector2d local = x_face
                                        ? Eigen::Vector2d(sign * box.half_x, a)
                                        : Eigen::Vector2d(a, sign * box.half_y);
      const Eigen::Vector2d xy = box.center + box.ToWorldDirection(local);
      const double floor_z = floor.Height(xy);
      for (double z = z_bottom + 0.5 * spacing; z < z_top; z += spacing) {
        if (z <= floor_z) continue;
        const Eigen::Vector3d p(xy.x(), xy.y(), z);
        const Eigen::Vector3d outside =
            p + kContactProbe * Eigen::Vector3d(normal.x(), normal.y(), 0.);
        if (scene_->IsInsideSolid(outside, 0.)) continue;
        points.push_back(
            WallTruthPoint{p.cast<float>(),
                           static_cast<float>(field_->Temperature(
                               p, Material::kConcrete, face)),
                           static_cast<float>(field_->AgeHours(face))});
      }
    }
  }
  return points;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
