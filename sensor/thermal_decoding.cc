#include "sensor/thermal_decoding.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace sensor {
namespace {

// FLIR Lepton "TLinear" output: kelvin times 100.
constexpr double kCentikelvinPerKelvin = 100.;
constexpr double kZeroCelsiusInKelvin = 273.15;

bool IsSixteenBit(const std::string& encoding) {
  return encoding == "16UC1" || encoding == "mono16";
}
bool IsEightBit(const std::string& encoding) {
  return encoding == "8UC1" || encoding == "mono8";
}
bool IsFloat(const std::string& encoding) { return encoding == "32FC1"; }

int ExpectedCvType(const std::string& encoding) {
  if (IsSixteenBit(encoding)) return CV_16UC1;
  if (IsEightBit(encoding)) return CV_8UC1;
  if (IsFloat(encoding)) return CV_32FC1;
  return -1;
}

// Black-body signal S(T) of FLIR's model, T in kelvin.
double PlanckSignal(double kelvin,
                    const proto::ThermalEncodingOptions& options) {
  return options.planck_r1() /
             (options.planck_r2() *
              (std::exp(options.planck_b() / kelvin) - options.planck_f())) -
         options.planck_o();
}

// Applies 'to_celsius' to every pixel of 'pixels' (of type T).
template <typename T, typename Function>
cv::Mat MapPixels(const cv::Mat& pixels, Function to_celsius) {
  cv::Mat celsius(pixels.rows, pixels.cols, CV_32FC1);
  for (int row = 0; row < pixels.rows; ++row) {
    const T* in = pixels.ptr<T>(row);
    float* out = celsius.ptr<float>(row);
    for (int col = 0; col < pixels.cols; ++col) {
      out[col] = static_cast<float>(to_celsius(static_cast<double>(in[col])));
    }
  }
  return celsius;
}

template <typename Function>
cv::Mat MapAnyPixels(const cv::Mat& pixels, Function to_celsius) {
  switch (pixels.type()) {
    case CV_8UC1:
      return MapPixels<uint8_t>(pixels, to_celsius);
    case CV_16UC1:
      return MapPixels<uint16_t>(pixels, to_celsius);
    default:
      return MapPixels<float>(pixels, to_celsius);
  }
}

// The apparent temperature corrected for emissivity < 1 (exactly the
// apparent one at 1).
double ObjectCelsius(const double apparent_celsius,
                     const proto::ThermalEncodingOptions& options) {
  if (options.emissivity() == 1.) return apparent_celsius;
  return ObjectCelsiusFromApparent(apparent_celsius, options.emissivity(),
                                   options.reflected_temperature_celsius());
}

std::string KindName(proto::ThermalEncodingOptions::Kind kind) {
  return proto::ThermalEncodingOptions::Kind_Name(kind);
}

}  // namespace

namespace {

// The surfaces' emissivity and the reflected temperature, which every kind
// uses.
absl::Status CheckEmissivity(const proto::ThermalEncodingOptions& options) {
  if (!(options.emissivity() > 0. && options.emissivity() <= 1.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "emissivity must be in (0, 1] (1: no correction; concrete about "
        "0.93), got ",
        options.emissivity()));
  }
  if (!std::isfinite(options.reflected_temperature_celsius()) ||
      options.reflected_temperature_celsius() <= -kZeroCelsiusInKelvin) {
    return absl::InvalidArgumentError(absl::StrCat(
        "reflected_temperature_celsius must be a finite temperature above "
        "absolute zero, got ",
        options.reflected_temperature_celsius()));
  }
  return absl::OkStatus();
}

absl::Status CheckKindOptions(const proto::ThermalEncodingOptions& options) {
  switch (options.kind()) {
    case proto::ThermalEncodingOptions::FROM_IMAGE_ENCODING:
      return absl::OkStatus();
    case proto::ThermalEncodingOptions::LINEAR:
      if (!std::isfinite(options.linear_scale()) ||
          options.linear_scale() == 0. ||
          !std::isfinite(options.linear_offset())) {
        return absl::InvalidArgumentError(absl::StrCat(
            "thermal encoding LINEAR needs a finite non-zero linear_scale and "
            "a "
            "finite linear_offset, got scale ",
            options.linear_scale(), " and offset ", options.linear_offset()));
      }
      return absl::OkStatus();
    case proto::ThermalEncodingOptions::FLIR_PLANCK: {
      const double values[] = {options.planck_r1(), options.planck_r2(),
                               options.planck_b(), options.planck_f(),
                               options.planck_o()};
      for (double value : values) {
        if (!std::isfinite(value)) {
          return absl::InvalidArgumentError(
              "thermal encoding FLIR_PLANCK: every Planck constant must be "
              "finite");
        }
      }
      if (options.planck_r1() <= 0. || options.planck_r2() <= 0. ||
          options.planck_b() <= 0.) {
        return absl::InvalidArgumentError(absl::StrCat(
            "thermal encoding FLIR_PLANCK needs positive planck_r1, planck_r2 "
            "and planck_b (from the camera's metadata), got R1=",
            options.planck_r1(), " R2=", options.planck_r2(),
            " B=", options.planck_b()));
      }
      return absl::OkStatus();
    }
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("unknown thermal encoding kind ", options.kind()));
  }
}

}  // namespace

absl::Status CheckThermalEncodingOptions(
    const proto::ThermalEncodingOptions& options) {
  if (absl::Status status = CheckKindOptions(options); !status.ok()) {
    return status;
  }
  return CheckEmissivity(options);
}

double ObjectCelsiusFromApparent(const double apparent_celsius,
                                 const double emissivity,
                                 const double reflected_celsius) {
  const double apparent = apparent_celsius + kZeroCelsiusInKelvin;
  const double reflected = reflected_celsius + kZeroCelsiusInKelvin;
  const double object_radiance =
      (std::pow(apparent, 4.) - (1. - emissivity) * std::pow(reflected, 4.)) /
      emissivity;
  if (!(object_radiance > 0.)) return std::numeric_limits<double>::quiet_NaN();
  return std::pow(object_radiance, 0.25) - kZeroCelsiusInKelvin;
}

double PlanckRawToCelsius(double raw,
                          const proto::ThermalEncodingOptions& options) {
  const double emissivity = options.emissivity();
  const double reflected = PlanckSignal(
      options.reflected_temperature_celsius() + kZeroCelsiusInKelvin, options);
  const double object_signal =
      (raw - (1. - emissivity) * reflected) / emissivity;
  const double argument =
      options.planck_r1() /
          (options.planck_r2() * (object_signal + options.planck_o())) +
      options.planck_f();
  if (!(object_signal + options.planck_o() > 0.) || !(argument > 1.)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return options.planck_b() / std::log(argument) - kZeroCelsiusInKelvin;
}

double PlanckCelsiusToRaw(double celsius,
                          const proto::ThermalEncodingOptions& options) {
  const double emissivity = options.emissivity();
  const double object = PlanckSignal(celsius + kZeroCelsiusInKelvin, options);
  const double reflected = PlanckSignal(
      options.reflected_temperature_celsius() + kZeroCelsiusInKelvin, options);
  return emissivity * object + (1. - emissivity) * reflected;
}

absl::StatusOr<cv::Mat> DecodeThermalImage(
    const ThermalImage& image, const proto::ThermalEncodingOptions& options,
    const std::string& topic) {
  const std::string& encoding = image.encoding;
  const auto error = [&](const std::string& what) {
    return absl::InvalidArgumentError(absl::StrCat("thermal image on topic '",
                                                   topic, "' with encoding '",
                                                   encoding, "': ", what));
  };
  const int expected_type = ExpectedCvType(encoding);
  if (expected_type < 0) {
    return error(
        "unsupported encoding (expected 16UC1, mono16, 32FC1, mono8 or 8UC1)");
  }
  if (image.pixels.type() != expected_type || image.pixels.channels() != 1) {
    return error(absl::StrCat("pixels have OpenCV type ", image.pixels.type(),
                              ", expected ", expected_type));
  }
  if (absl::Status status = CheckThermalEncodingOptions(options);
      !status.ok()) {
    return error(std::string(status.message()));
  }
  switch (options.kind()) {
    case proto::ThermalEncodingOptions::FROM_IMAGE_ENCODING:
      if (IsSixteenBit(encoding)) {
        return MapAnyPixels(image.pixels, [&options](double raw) {
          return ObjectCelsius(
              raw / kCentikelvinPerKelvin - kZeroCelsiusInKelvin, options);
        });
      }
      if (IsFloat(encoding)) {
        if (options.emissivity() == 1.) return image.pixels.clone();
        return MapAnyPixels(image.pixels, [&options](double celsius) {
          return ObjectCelsius(celsius, options);
        });
      }
      return error(
          "8-bit pixels carry no temperature by themselves; set the camera's "
          "encoding.kind to LINEAR with its scale and offset");
    case proto::ThermalEncodingOptions::LINEAR: {
      const double scale = options.linear_scale();
      const double offset = options.linear_offset();
      return MapAnyPixels(image.pixels, [scale, offset, &options](double raw) {
        return ObjectCelsius(scale * raw + offset, options);
      });
    }
    case proto::ThermalEncodingOptions::FLIR_PLANCK:
      if (!IsSixteenBit(encoding)) {
        return error(
            absl::StrCat("encoding.kind ",
                         KindName(proto::ThermalEncodingOptions::FLIR_PLANCK),
                         " needs 16-bit raw counts (16UC1 or mono16)"));
      }
      return MapAnyPixels(image.pixels, [&options](double raw) {
        return PlanckRawToCelsius(raw, options);
      });
    default:
      return error(absl::StrCat("unknown encoding kind ", options.kind()));
  }
}

}  // namespace sensor
}  // namespace thermal_slam
