#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_SAMPLER_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_SAMPLER_H_

#include "Eigen/Core"
#include "ceres/cubic_interpolation.h"
#include "opencv2/core/mat.hpp"

namespace thermal_slam {
namespace calibration {

// A thermal image (degC), optionally blurred, sampled between pixels by
// Ceres's bicubic interpolation (smooth, so the calibration's solver gets
// derivatives). Pixel centres at integer coordinates, (0, 0) the top-left
// pixel's, as thermal::CameraProjector; outside the image the border pixels
// repeat. Non-finite pixels are replaced by the mean of the finite ones.
// Holds pointers into itself: neither copyable nor movable.
class ImageSampler {
 public:
  // 'celsius' CV_32FC1; blurred with a Gaussian of 'blur_sigma' pixels when
  // that is > 0, then kept at 1 / 'downsample' of its size (block means):
  // coordinates stay those of 'celsius'.
  ImageSampler(const cv::Mat& celsius, double blur_sigma, int downsample = 1);
  ImageSampler(const ImageSampler&) = delete;
  ImageSampler& operator=(const ImageSampler&) = delete;

  // The value at pixel (u, v) (u right, v down, in the coordinates of the
  // image given); T double or a ceres::Jet.
  template <typename T>
  T Sample(const T& u, const T& v) const {
    T value;
    interpolator_.Evaluate((v + 0.5) / downsample_ - 0.5,
                           (u + 0.5) / downsample_ - 0.5, &value);
    return value;
  }
  // The value and its gradient (per pixel, u and v).
  double SampleWithGradient(const Eigen::Vector2d& pixel,
                            Eigen::Vector2d* gradient) const;
  // True if 'pixel' lies at least 'border' pixels inside the image.
  bool Inside(const Eigen::Vector2d& pixel, double border) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  static cv::Mat Prepare(const cv::Mat& celsius, double blur_sigma,
                         int downsample);

  const int width_;
  const int height_;
  const double downsample_;
  const cv::Mat image_;
  const ceres::Grid2D<float, 1> grid_;
  const ceres::BiCubicInterpolator<ceres::Grid2D<float, 1>> interpolator_;
};

// The standard deviation of ImageSampler's gradient (per pixel, along one
// axis, at a random place between pixels) of an image of unit white noise
// blurred with 'blur_sigma': times the pixel noise, the gradient that noise
// alone gives. Measured on a fixed noise image.
double GradientNoiseGain(double blur_sigma);

// The standard deviation of the pixel noise of 'celsius' (degC) from the
// median of the absolute 3 x 3 Laplacian N = [1 -2 1; -2 4 -2; 1 -2 1]
// (6 sigma for white noise): robust to the edges and texture a minority of
// pixels have.
double EstimateImageNoise(const cv::Mat& celsius);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_IMAGE_SAMPLER_H_
