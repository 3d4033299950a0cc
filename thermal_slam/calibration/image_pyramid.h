#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_PYRAMID_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_PYRAMID_H_

#include <array>
#include <memory>

#include "Eigen/Core"
#include "opencv2/core/mat.hpp"
#include "thermal_slam/calibration/image_sampler.h"

namespace thermal_slam {
namespace calibration {

// One thermal image at several blurs, so that the calibration can compare
// the views of a wall point at one blur in metres on the wall whatever each
// view's distance: octave 0 is the image itself, octave o >= 1 the image
// blurred by a Gaussian of 2^(o - 1) pixels, kept at 1 / 2^(o - 1) of its
// size. A blur between two octaves is their blend. Coordinates are always
// the image's pixels.
class ImagePyramid {
 public:
  static constexpr int kNumOctaves = 6;  // up to 16 pixels of blur

  // How to sample a blur: (1 - weight) octave + weight (octave + 1).
  struct Blend {
    int octave = 0;
    double weight = 0.;
  };

  explicit ImagePyramid(const cv::Mat& celsius);

  // The blend nearest a Gaussian of 'sigma' pixels: between the image and
  // octave 1 linearly in sigma below one pixel, between octaves linearly in
  // log2(sigma) above; the largest octave beyond it.
  static Blend BlendFor(double sigma);
  // The octave whose blur is nearest 'sigma' (in log2 above one pixel).
  static int NearestOctave(double sigma);
  // The Gaussian blur of octave 'octave' (pixels).
  static double OctaveBlur(int octave);

  template <typename T>
  T Sample(const T& u, const T& v, const Blend& blend) const {
    const T a = octaves_[blend.octave]->Sample(u, v);
    if (blend.weight == 0.) return a;
    return (1. - blend.weight) * a +
           blend.weight * octaves_[blend.octave + 1]->Sample(u, v);
  }
  const ImageSampler& octave(int octave) const { return *octaves_[octave]; }
  bool Inside(const Eigen::Vector2d& pixel, double border) const {
    return octaves_[0]->Inside(pixel, border);
  }
  int height() const { return octaves_[0]->height(); }

 private:
  std::array<std::unique_ptr<ImageSampler>, kNumOctaves> octaves_;
};

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_PYRAMID_H_
