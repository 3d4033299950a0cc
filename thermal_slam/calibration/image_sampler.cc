#include "thermal_slam/calibration/image_sampler.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/math.h"
#include "glog/logging.h"
#include "opencv2/imgproc.hpp"

namespace thermal_slam {
namespace calibration {

ImageSampler::ImageSampler(const cv::Mat& celsius, const double blur_sigma,
                           const int downsample)
    : width_(celsius.cols),
      height_(celsius.rows),
      downsample_(downsample),
      image_(Prepare(celsius, blur_sigma, downsample)),
      grid_(image_.ptr<float>(0), 0, image_.rows, 0, image_.cols),
      interpolator_(grid_) {}

cv::Mat ImageSampler::Prepare(const cv::Mat& celsius, const double blur_sigma,
                              const int downsample) {
  CHECK_EQ(celsius.type(), CV_32FC1);
  cv::Mat image = celsius.clone();
  double sum = 0.;
  int count = 0;
  for (int v = 0; v < image.rows; ++v) {
    const float* row = image.ptr<float>(v);
    for (int u = 0; u < image.cols; ++u) {
      if (std::isfinite(row[u])) {
        sum += row[u];
        ++count;
      }
    }
  }
  const float mean = count > 0 ? static_cast<float>(sum / count) : 0.f;
  for (int v = 0; v < image.rows; ++v) {
    float* row = image.ptr<float>(v);
    for (int u = 0; u < image.cols; ++u) {
      if (!std::isfinite(row[u])) row[u] = mean;
    }
  }
  if (blur_sigma > 0.) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), blur_sigma, blur_sigma,
                     cv::BORDER_REPLICATE);
  }
  if (downsample > 1) {
    cv::Mat smaller;
    cv::resize(image, smaller,
               cv::Size(std::max(1, image.cols / downsample),
                        std::max(1, image.rows / downsample)),
               0., 0., cv::INTER_AREA);
    return smaller;
  }
  return image;
}

double ImageSampler::SampleWithGradient(const Eigen::Vector2d& pixel,
                                        Eigen::Vector2d* gradient) const {
  double value, d_row, d_column;
  interpolator_.Evaluate((pixel.y() + 0.5) / downsample_ - 0.5,
                         (pixel.x() + 0.5) / downsample_ - 0.5, &value, &d_row,
                         &d_column);
  *gradient = Eigen::Vector2d(d_column, d_row) / downsample_;
  return value;
}

bool ImageSampler::Inside(const Eigen::Vector2d& pixel,
                          const double border) const {
  return pixel.x() >= border && pixel.y() >= border &&
         pixel.x() <= width_ - 1 - border && pixel.y() <= height_ - 1 - border;
}

double GradientNoiseGain(const double blur_sigma) {
  constexpr int kSize = 64;
  constexpr int kSamples = 2000;
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.f, 1.f);
  cv::Mat image(kSize, kSize, CV_32FC1);
  for (int v = 0; v < kSize; ++v) {
    for (int u = 0; u < kSize; ++u) image.at<float>(v, u) = noise(random);
  }
  const ImageSampler sampler(image, blur_sigma);
  // Away from the border, which the blur and the interpolation repeat.
  const double margin = 4. + 3. * blur_sigma;
  std::uniform_real_distribution<double> place(margin, kSize - 1 - margin);
  double sum = 0.;
  for (int i = 0; i < kSamples; ++i) {
    Eigen::Vector2d gradient;
    sampler.SampleWithGradient(Eigen::Vector2d(place(random), place(random)),
                               &gradient);
    sum += gradient.squaredNorm();
  }
  return std::sqrt(sum / (2. * kSamples));
}

double EstimateImageNoise(const cv::Mat& celsius) {
  CHECK_EQ(celsius.type(), CV_32FC1);
  if (celsius.rows < 3 || celsius.cols < 3) return 0.;
  std::vector<double> magnitudes;
  magnitudes.reserve(static_cast<size_t>(celsius.rows) * celsius.cols);
  for (int v = 1; v + 1 < celsius.rows; ++v) {
    const float* above = celsius.ptr<float>(v - 1);
    const float* row = celsius.ptr<float>(v);
    const float* below = celsius.ptr<float>(v + 1);
    for (int u = 1; u + 1 < celsius.cols; ++u) {
      const double laplacian = above[u - 1] - 2. * above[u] + above[u + 1] -
                               2. * row[u - 1] + 4. * row[u] - 2. * row[u + 1] +
                               below[u - 1] - 2. * below[u] + below[u + 1];
      if (std::isfinite(laplacian)) magnitudes.push_back(std::abs(laplacian));
    }
  }
  if (magnitudes.empty()) return 0.;
  const auto middle = magnitudes.begin() + magnitudes.size() / 2;
  std::nth_element(magnitudes.begin(), middle, magnitudes.end());
  // For white noise of sigma the Laplacian has sigma * sqrt(36) = 6 sigma.
  return 1.4826 * *middle / 6.;
}

}  // namespace calibration
}  // namespace thermal_slam
