#include "thermal_slam/calibration/calibration_views.h"

#include <algorithm>
#include <cmath>

#include "thermal_slam/calibration/image_sampler.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Views the image noise is estimated from.
constexpr size_t kNoiseViews = 64;
// The first level's blur is this fraction of the windows in pixels; levels
// halve it down to kMinBlur, then the images are used as they are.
constexpr double kFirstBlurOfWindow = 0.25;
constexpr double kMinBlur = 1.;

}  // namespace

// The pose of image 'image' at the time offset, or nullopt outside the
// trajectory.
std::optional<ViewPose> ViewOf(const CalibrationData& data, const int image,
                               const double time_offset) {
  const std::optional<FixedTrajectory::Pose> pose = data.trajectory.At(
      data.images[image].stamp + common::FromSeconds(time_offset));
  if (!pose.has_value()) return std::nullopt;
  ViewPose view;
  view.image = image;
  view.linearized_at = time_offset;
  view.pose = *pose;
  view.laser_height = data.trajectory.laser_height();
  return view;
}

// The views of the images within the trajectory (by a margin of the time
// offset window), linearised at 'time_offset'.
std::vector<ViewPose> MakeViews(const CalibrationData& data,
                                const double time_offset, const double window) {
  std::vector<ViewPose> views;
  for (int i = 0; i < static_cast<int>(data.images.size()); ++i) {
    if (!ViewOf(data, i, time_offset - window).has_value() ||
        !ViewOf(data, i, time_offset + window).has_value()) {
      continue;
    }
    views.push_back(*ViewOf(data, i, time_offset));
    views.back().segment =
        static_cast<int>(views.size() - 1) / kViewsPerSegment;
  }
  return views;
}

void Relinearize(const CalibrationData& data, const double time_offset,
                 std::vector<ViewPose>* views) {
  for (ViewPose& view : *views) {
    std::optional<ViewPose> moved = ViewOf(data, view.image, time_offset);
    if (!moved.has_value()) continue;
    moved->segment = view.segment;
    view = *moved;
  }
}

// RMS over the views of |yaw rate| fx + |velocity| fx / depth (px/s).
double ImageMotionRate(const std::vector<ViewPose>& views, const double fx,
                       const double depth) {
  double sum = 0.;
  for (const ViewPose& view : views) {
    const double rate = std::abs(view.pose.rate.z()) * fx +
                        view.pose.rate.head<2>().norm() * fx / depth;
    sum += rate * rate;
  }
  return views.empty() ? 0. : std::sqrt(sum / views.size());
}

// The median of the per-image noise estimates.
double ImageNoise(const CalibrationData& data,
                  const std::vector<ViewPose>& views) {
  std::vector<double> noise;
  const size_t stride = std::max<size_t>(1, views.size() / kNoiseViews);
  for (size_t k = 0; k < views.size(); k += stride) {
    noise.push_back(EstimateImageNoise(data.images[views[k].image].celsius));
  }
  if (noise.empty()) return 0.;
  std::nth_element(noise.begin(), noise.begin() + noise.size() / 2,
                   noise.end());
  return noise[noise.size() / 2];
}

// The blur of each level in metres on the walls: a quarter of the windows'
// largest reach in pixels at the median viewing distance, halving while
// that is at least kMinBlur pixels there, then none.
std::vector<double> LevelBlurs(const CameraCalibratorOptions& options,
                               const ParameterArray& pixel_units) {
  double reach = 0.;
  for (int i = 0; i < kNumParameters; ++i) {
    const double window = i < kTranslationX ? options.max_rotation_error
                          : i < kTimeOffset ? options.max_translation_error
                                            : options.max_time_offset_error;
    reach = std::max(reach, window / pixel_units[i]);
  }
  // Metres per pixel at the median viewing distance.
  const double metres = pixel_units[kTranslationZ];
  std::vector<double> blurs;
  for (double blur = kFirstBlurOfWindow * reach; blur >= kMinBlur; blur /= 2.) {
    blurs.push_back(blur * metres);
  }
  blurs.push_back(0.);
  return blurs;
}

ParameterArray Windows(const CameraCalibratorOptions& options) {
  ParameterArray windows;
  for (int i = 0; i < kNumParameters; ++i) {
    windows[i] = i < kTranslationX ? options.max_rotation_error
                 : i < kTimeOffset ? options.max_translation_error
                                   : options.max_time_offset_error;
  }
  return windows;
}

}  // namespace calibration
}  // namespace thermal_slam
