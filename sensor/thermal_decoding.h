#ifndef THERMAL_SLAM_SENSOR_THERMAL_DECODING_H_
#define THERMAL_SLAM_SENSOR_THERMAL_DECODING_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "opencv2/core/mat.hpp"
#include "proto/sensor_options.pb.h"
#include "sensor/thermal_image.h"

namespace thermal_slam {
namespace sensor {

// Checks that 'options' describe a usable conversion (finite constants, a
// non-zero linear scale, positive Planck R1/R2/B, emissivity in (0, 1]).
absl::Status CheckThermalEncodingOptions(
    const proto::ThermalEncodingOptions& options);

// Turns the raw pixels of 'image' into degrees Celsius (CV_32FC1, same size) as
// 'options' say:
//  - FROM_IMAGE_ENCODING: "16UC1"/"mono16" are FLIR Lepton TLinear centikelvin
//    (degC = raw / 100 - 273.15), "32FC1" is already degC;
//  - LINEAR: degC = linear_scale * raw + linear_offset for 8-bit, 16-bit or
//    float pixels;
//  - FLIR_PLANCK: 16-bit raw counts through FLIR's Planck relation (see
//    PlanckRawToCelsius).
// The first two give the camera's apparent temperature, which is corrected
// for the surfaces' emissivity and the reflected temperature when
// emissivity < 1 (ObjectCelsiusFromApparent); FLIR_PLANCK corrects in its
// signal.
// A pixel outside the conversion's domain (a Planck logarithm of a
// non-positive number, a NaN float pixel) becomes NaN. An encoding the kind
// cannot decode, or pixels whose type does not match the encoding, is an
// InvalidArgument error naming 'topic' and the encoding.
absl::StatusOr<cv::Mat> DecodeThermalImage(
    const ThermalImage& image, const proto::ThermalEncodingOptions& options,
    const std::string& topic);

// The object temperature behind a camera's apparent temperature (degC) of a
// grey surface of 'emissivity' that reflects surroundings at
// 'reflected_celsius', by the Stefan-Boltzmann law:
//   T_app^4 = e * T_obj^4 + (1 - e) * T_refl^4   (kelvin)
// Total radiance stands in for the camera's 8-14 um band: in the band the
// radiance grows about as T^4.1 near 300 K, so the error is a few hundredths
// of a degree per degree of T_app - T_refl at e = 0.93. NaN when the
// reflection alone outshines the reading.
double ObjectCelsiusFromApparent(double apparent_celsius, double emissivity,
                                 double reflected_celsius);

// FLIR's radiometric model for one raw count S, with the object signal
// corrected for emissivity e and the reflected temperature T_refl:
//   S(T)  = R1 / (R2 * (exp(B / T) - F)) - O        (signal of a black body)
//   S_obj = (S - (1 - e) * S(T_refl)) / e
//   T[K]  = B / ln(R1 / (R2 * (S_obj + O)) + F)
// Returns NaN when the logarithm's argument is not positive. Atmospheric
// transmission is not modelled (short distances indoors).
double PlanckRawToCelsius(double raw,
                          const proto::ThermalEncodingOptions& options);

// The inverse: the raw count a FLIR camera with these constants reports for an
// object at 'celsius' (emissivity and reflected temperature included).
double PlanckCelsiusToRaw(double celsius,
                          const proto::ThermalEncodingOptions& options);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_THERMAL_DECODING_H_
