#include "thermal_slam/calibration/recorded_images.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "io/builtin_sources.h"
#include "sensor/camera_model.h"
#include "sensor/sensor_source.h"
#include "sensor/thermal_decoding.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Keeps every stride-th image of a stream, doubling the stride (and
// dropping every other image kept) whenever more than twice 'max' are kept:
// at the end between max and 2 max images (or all), evenly spread.
class ImageThinner {
 public:
  explicit ImageThinner(const int max) : max_(std::max(1, max)) {}

  void Add(sensor::ThermalImage image) {
    if (count_++ % stride_ != 0) return;
    kept_.push_back(std::move(image));
    if (static_cast<int>(kept_.size()) <= 2 * max_) return;
    std::vector<sensor::ThermalImage> half;
    for (size_t i = 0; i < kept_.size(); i += 2) {
      half.push_back(std::move(kept_[i]));
    }
    kept_ = std::move(half);
    stride_ *= 2;
  }

  // At most 'max' of the images kept, evenly spread.
  std::vector<sensor::ThermalImage> Take() {
    std::vector<sensor::ThermalImage> chosen;
    const size_t n = kept_.size();
    const size_t count = std::min(n, static_cast<size_t>(max_));
    for (size_t i = 0; i < count; ++i) {
      chosen.push_back(std::move(kept_[i * n / count]));
    }
    return chosen;
  }

  int64_t count() const { return count_; }

 private:
  const int max_;
  int64_t count_ = 0;
  int64_t stride_ = 1;
  std::vector<sensor::ThermalImage> kept_;
};

absl::Status CheckInputs(const proto::ThermalSlamOptions& options,
                         const std::vector<std::string>& inputs) {
  if (options.sensors().thermal_camera().image_topic().empty()) {
    return absl::InvalidArgumentError(
        "sensors.thermal_camera.image_topic is empty: the calibration needs "
        "the thermal camera's images");
  }
  if (inputs.empty()) {
    return absl::InvalidArgumentError("no input recording given (--input)");
  }
  for (const std::string& input : inputs) {
    std::error_code error;
    if (!std::filesystem::exists(input, error)) {
      return absl::NotFoundError(
          absl::StrCat("input ", input, ": no such file"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<RecordedImages> ReadThermalImages(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& inputs, const int max_images) {
  if (absl::Status status = CheckInputs(options, inputs); !status.ok()) {
    return status;
  }
  const proto::ThermalCameraOptions& camera =
      options.sensors().thermal_camera();
  io::RegisterBuiltinSources();
  absl::StatusOr<std::unique_ptr<sensor::SensorSource>> source =
      sensor::CreateSensorSource(options, inputs);
  if (!source.ok()) return source.status();
  ImageThinner thinner(max_images);
  std::optional<sensor::CameraCalibration> calibration;
  for (;;) {
    absl::StatusOr<std::optional<sensor::SensorMessage>> message =
        (*source)->Next();
    if (!message.ok()) return message.status();
    if (!message->has_value()) break;
    sensor::SensorMessage& m = **message;
    if (m.sensor_id == camera.image_topic()) {
      if (auto* image = std::get_if<sensor::ThermalImage>(&m.data)) {
        thinner.Add(std::move(*image));
      }
    } else if (!calibration.has_value() &&
               !camera.camera_info_topic().empty() &&
               m.sensor_id == camera.camera_info_topic()) {
      if (auto* info = std::get_if<sensor::CameraCalibration>(&m.data)) {
        calibration = *info;
      }
    }
  }
  const std::string inputs_text = absl::StrJoin(inputs, ", ");
  if (thinner.count() == 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        inputs_text, ": no image on the thermal camera's topic ",
        camera.image_topic(), " (sensors.thermal_camera.image_topic)"));
  }
  if (!calibration.has_value() && camera.has_intrinsics()) {
    absl::StatusOr<sensor::CameraCalibration> lua =
        sensor::CameraCalibrationFromOptions(camera.intrinsics(),
                                             "thermal_camera");
    if (!lua.ok()) return lua.status();
    calibration = *lua;
  }
  if (!calibration.has_value()) {
    return absl::FailedPreconditionError(absl::StrCat(
        inputs_text, ": no camera info on ",
        camera.camera_info_topic().empty() ? std::string("(no topic)")
                                           : camera.camera_info_topic(),
        " (sensors.thermal_camera.camera_info_topic) and no "
        "sensors.thermal_camera.intrinsics"));
  }
  RecordedImages recorded;
  recorded.calibration = *calibration;
  recorded.num_read = thinner.count();
  absl::Status first_error;
  for (sensor::ThermalImage& image : thinner.Take()) {
    absl::StatusOr<cv::Mat> celsius = sensor::DecodeThermalImage(
        image, camera.encoding(), camera.image_topic());
    if (celsius.ok() && (celsius->cols != calibration->width ||
                         celsius->rows != calibration->height)) {
      celsius = absl::InvalidArgumentError(
          absl::StrCat("image is ", celsius->cols, "x", celsius->rows,
                       " but the calibration is ", calibration->width, "x",
                       calibration->height));
    }
    if (!celsius.ok()) {
      if (first_error.ok()) first_error = celsius.status();
      continue;
    }
    recorded.images.push_back(CalibrationImage{image.time, *celsius});
  }
  if (recorded.images.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(inputs_text, ": no image on ", camera.image_topic(),
                     " decodes: ", first_error.message()));
  }
  return recorded;
}

}  // namespace calibration
}  // namespace thermal_slam
