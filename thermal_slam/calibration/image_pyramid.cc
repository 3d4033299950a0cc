#include "thermal_slam/calibration/image_pyramid.h"

#include <algorithm>
#include <cmath>

namespace thermal_slam {
namespace calibration {

ImagePyramid::ImagePyramid(const cv::Mat& celsius) {
  octaves_[0] = std::make_unique<ImageSampler>(celsius, 0.);
  for (int o = 1; o < kNumOctaves; ++o) {
    const int factor = 1 << (o - 1);
    octaves_[o] =
        std::make_unique<ImageSampler>(celsius, OctaveBlur(o), factor);
  }
}

double ImagePyramid::OctaveBlur(const int octave) {
  return octave == 0 ? 0. : std::ldexp(1., octave - 1);
}

ImagePyramid::Blend ImagePyramid::BlendFor(const double sigma) {
  Blend blend;
  if (!(sigma > 0.)) return blend;
  if (sigma < 1.) {
    blend.weight = sigma;
    return blend;
  }
  const double level = std::log2(sigma) + 1.;  // octave 1 at one pixel
  blend.octave = std::min(static_cast<int>(std::floor(level)), kNumOctaves - 1);
  blend.weight = blend.octave == kNumOctaves - 1 ? 0. : level - blend.octave;
  return blend;
}

int ImagePyramid::NearestOctave(const double sigma) {
  if (!(sigma >= 0.5)) return 0;
  return std::clamp(static_cast<int>(std::lround(std::log2(sigma) + 1.)), 1,
                    kNumOctaves - 1);
}

}  // namespace calibration
}  // namespace thermal_slam
