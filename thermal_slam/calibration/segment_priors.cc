#include "thermal_slam/calibration/segment_priors.h"

#include <array>

#include "Eigen/Geometry"
#include "ceres/ceres.h"

namespace thermal_slam {
namespace calibration {
namespace {

std::array<double, kSegmentSize> PriorScales(const SegmentPriors& priors) {
  return {priors.height, priors.tilt, priors.tilt};
}

// r = scale .* segment.
class SegmentPriorCost
    : public ceres::SizedCostFunction<kSegmentSize, kSegmentSize> {
 public:
  explicit SegmentPriorCost(const std::array<double, kSegmentSize>& inverse)
      : inverse_(inverse) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int c = 0; c < kSegmentSize; ++c) {
      residuals[c] = inverse_[c] * parameters[0][c];
    }
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int r = 0; r < kSegmentSize; ++r) {
        for (int c = 0; c < kSegmentSize; ++c) {
          jacobians[0][r * kSegmentSize + c] = r == c ? inverse_[c] : 0.;
        }
      }
    }
    return true;
  }

 private:
  const std::array<double, kSegmentSize> inverse_;
};

}  // namespace

void AddSegmentPriors(const SegmentPriors& priors,
                      const std::vector<bool>& used,
                      std::vector<SegmentCorrection>* segments,
                      ceres::Problem* problem) {
  std::array<double, kSegmentSize> inverse = PriorScales(priors);
  for (double& value : inverse) value = 1. / value;
  for (size_t i = 0; i < segments->size(); ++i) {
    if (!used[i]) continue;
    problem->AddResidualBlock(new SegmentPriorCost(inverse), nullptr,
                              (*segments)[i].data());
  }
}

void MoveSegmentMeans(const std::array<bool, kSegmentSize>& into_camera,
                      std::vector<SegmentCorrection>* segments,
                      CameraCorrection* correction) {
  if (segments->empty()) return;
  SegmentCorrection mean{};
  for (const SegmentCorrection& segment : *segments) {
    for (int c = 0; c < kSegmentSize; ++c) mean[c] += segment[c];
  }
  for (int c = 0; c < kSegmentSize; ++c) {
    mean[c] = into_camera[c] ? mean[c] / segments->size() : 0.;
  }
  for (SegmentCorrection& segment : *segments) {
    for (int c = 0; c < kSegmentSize; ++c) segment[c] -= mean[c];
  }
  correction->translation[2] += mean[0];
  // A tilt of the laser about the level frame's x (forward) and y axes is,
  // to first order, the camera's roll and pitch about the laser's.
  const Eigen::Quaterniond tilt(
      Eigen::AngleAxisd(mean[1], Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(mean[2], Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d vector(correction->rotation.data());
  const double angle = vector.norm();
  const Eigen::Quaterniond current =
      angle > 0. ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, vector / angle))
                 : Eigen::Quaterniond::Identity();
  const Eigen::AngleAxisd moved(tilt * current);
  const Eigen::Vector3d result = moved.angle() * moved.axis();
  correction->rotation = {result.x(), result.y(), result.z()};
}

}  // namespace calibration
}  // namespace thermal_slam
