#include "sensor/thermal_decoding.h"

#include <cmath>
#include <string>

#include "common/testing/shared_data.h"
#include "gtest/gtest.h"
#include "opencv2/core.hpp"
#include "opencv2/imgcodecs.hpp"

namespace thermal_slam {
namespace sensor {
namespace {

using common::testing::DataFileExists;

const std::string kThermalDir = common::testing::SharedDataPath("thermal/");

// Options of a camera looking at black bodies (no emissivity correction).
proto::ThermalEncodingOptions BlackBody() {
  proto::ThermalEncodingOptions options;
  options.set_emissivity(1.);
  options.set_reflected_temperature_celsius(20.);
  return options;
}

proto::ThermalEncodingOptions Planck(double r1, double r2, double b, double f,
                                     double o, double emissivity) {
  proto::ThermalEncodingOptions options = BlackBody();
  options.set_kind(proto::ThermalEncodingOptions::FLIR_PLANCK);
  options.set_planck_r1(r1);
  options.set_planck_r2(r2);
  options.set_planck_b(b);
  options.set_planck_f(f);
  options.set_planck_o(o);
  options.set_emissivity(emissivity);
  options.set_reflected_temperature_celsius(20.);
  return options;
}

ThermalImage MakeImage(const std::string& encoding, const cv::Mat& pixels) {
  ThermalImage image;
  image.encoding = encoding;
  image.pixels = pixels;
  return image;
}

struct RealFrame {
  std::string path;
  proto::ThermalEncodingOptions options = BlackBody();
  int raw_min, raw_max;
  double celsius_min, celsius_max;  // from the data README
};

// The README's figures: raw range and degC range with emissivity 1 (no
// emissivity or atmosphere correction).
TEST(ThermalDecodingTest, RealFlirFramesSpanTheDocumentedRanges) {
  const RealFrame frames[] = {
      {"flirpy/frame_000000_raw.tiff", Planck(364058, 1, 1428, 1, -228, 1.),
       2623, 2739, 10.7, 13.4},
      {"flirpy/frame_000000_le_raw.tiff",
       Planck(16125.788, 0.010903412, 1420.1, 1, -5588, 1.), 17899, 19192, 22.9,
       29.1},
      {"thermimage/IR_2412_raw.tiff",
       Planck(21106.77, 0.012545258, 1501, 1, -7340, 1.), 17917, 20218, 22.6,
       34.4},
  };
  for (const RealFrame& frame : frames) {
    SCOPED_TRACE(frame.path);
    ASSERT_TRUE(DataFileExists(kThermalDir + frame.path));
    const cv::Mat raw =
        cv::imread(kThermalDir + frame.path, cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(raw.empty());
    ASSERT_EQ(raw.type(), CV_16UC1);
    double raw_min, raw_max;
    cv::minMaxLoc(raw, &raw_min, &raw_max);
    EXPECT_EQ(raw_min, frame.raw_min);
    EXPECT_EQ(raw_max, frame.raw_max);
    const auto celsius =
        DecodeThermalImage(MakeImage("mono16", raw), frame.options, "/flir");
    ASSERT_TRUE(celsius.ok()) << celsius.status();
    ASSERT_EQ(celsius->type(), CV_32FC1);
    ASSERT_EQ(celsius->size(), raw.size());
    double min_c, max_c;
    cv::minMaxLoc(*celsius, &min_c, &max_c);
    EXPECT_NEAR(min_c, frame.celsius_min, 0.05);
    EXPECT_NEAR(max_c, frame.celsius_max, 0.05);
    EXPECT_EQ(cv::countNonZero(*celsius != *celsius), 0);  // no NaN
  }
}

TEST(ThermalDecodingTest, DuoProRHandComputedPixel) {
  // raw 2623: S + O = 2395, R1 / 2395 + 1 = 153.0075..., ln = 5.03049...,
  // T = 1428 / 5.03049 = 283.869 K = 10.72 degC.
  const auto options = Planck(364058, 1, 1428, 1, -228, 1.);
  const double expected = 1428. / std::log(364058. / 2395. + 1.) - 273.15;
  EXPECT_NEAR(PlanckRawToCelsius(2623, options), expected, 1e-9);
  EXPECT_NEAR(expected, 10.72, 0.01);
}

TEST(ThermalDecodingTest, LzwTiffDecodes) {
  ASSERT_TRUE(DataFileExists(kThermalDir + "flirpy/example_radiometric.tiff"));
  const cv::Mat raw = cv::imread(
      kThermalDir + "flirpy/example_radiometric.tiff", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(raw.empty());
  ASSERT_EQ(raw.type(), CV_16UC1);
  const auto celsius = DecodeThermalImage(
      MakeImage("16UC1", raw), Planck(364058, 1, 1428, 1, -228, 0.94), "/duo");
  ASSERT_TRUE(celsius.ok()) << celsius.status();
  EXPECT_EQ(raw.cols, 640);
  EXPECT_EQ(raw.rows, 512);
  // The README gives no constants for this unit, so only the mapping is
  // checked: Planck's relation is monotonic, so the extreme raw counts give
  // the extreme temperatures.
  double raw_min, raw_max, min_c, max_c;
  cv::minMaxLoc(raw, &raw_min, &raw_max);
  cv::minMaxLoc(*celsius, &min_c, &max_c);
  EXPECT_EQ(raw_min, 6743);
  EXPECT_EQ(raw_max, 7077);
  const auto options = Planck(364058, 1, 1428, 1, -228, 0.94);
  EXPECT_NEAR(min_c, PlanckRawToCelsius(raw_min, options), 1e-3);
  EXPECT_NEAR(max_c, PlanckRawToCelsius(raw_max, options), 1e-3);
  EXPECT_LT(min_c, max_c);
  EXPECT_EQ(cv::countNonZero(*celsius != *celsius), 0);
}

TEST(ThermalDecodingTest, EmissivityCorrectionInvertsTheForwardModel) {
  const auto options = Planck(364058, 1, 1428, 1, -228, 0.94);
  for (double celsius : {-10., 5., 20., 35., 60.}) {
    const double raw = PlanckCelsiusToRaw(celsius, options);
    EXPECT_NEAR(PlanckRawToCelsius(raw, options), celsius, 1e-6);
  }
  // An object colder than the reflected 20 degC looks warmer than it is, so
  // the correction makes it colder than the uncorrected value; a warmer one
  // warmer.
  auto uncorrected = options;
  uncorrected.set_emissivity(1.);
  EXPECT_LT(PlanckRawToCelsius(2623, options),
            PlanckRawToCelsius(2623, uncorrected));
  const double warm_raw = PlanckCelsiusToRaw(40., uncorrected);
  EXPECT_GT(PlanckRawToCelsius(warm_raw, options), 40.);
  // At the reflected temperature emissivity does not matter.
  const double at_reflected = PlanckCelsiusToRaw(20., uncorrected);
  EXPECT_NEAR(PlanckRawToCelsius(at_reflected, options), 20., 1e-6);
}

TEST(ThermalDecodingTest, PlanckOutsideDomainIsNaN) {
  const auto options = Planck(364058, 1, 1428, 1, -228, 1.);
  EXPECT_TRUE(std::isnan(PlanckRawToCelsius(100, options)));  // S + O < 0
  cv::Mat raw(1, 2, CV_16UC1);
  raw.at<uint16_t>(0, 0) = 0;
  raw.at<uint16_t>(0, 1) = 2700;
  const auto celsius =
      DecodeThermalImage(MakeImage("16UC1", raw), options, "/t");
  ASSERT_TRUE(celsius.ok());
  EXPECT_TRUE(std::isnan(celsius->at<float>(0, 0)));
  EXPECT_FALSE(std::isnan(celsius->at<float>(0, 1)));
}

TEST(ThermalDecodingTest, CentikelvinAndFloatFromEncoding) {
  proto::ThermalEncodingOptions options = BlackBody();  // FROM_IMAGE_ENCODING
  cv::Mat raw(2, 2, CV_16UC1);
  raw.at<uint16_t>(0, 0) = 27315;  // 0 degC
  raw.at<uint16_t>(0, 1) = 29815;  // 25 degC
  raw.at<uint16_t>(1, 0) = 0;      // absolute zero
  raw.at<uint16_t>(1, 1) = 31065;  // 37.5 degC
  for (const std::string encoding : {"16UC1", "mono16"}) {
    const auto celsius =
        DecodeThermalImage(MakeImage(encoding, raw), options, "/lepton");
    ASSERT_TRUE(celsius.ok()) << celsius.status();
    EXPECT_NEAR(celsius->at<float>(0, 0), 0.f, 1e-4);
    EXPECT_NEAR(celsius->at<float>(0, 1), 25.f, 1e-4);
    EXPECT_NEAR(celsius->at<float>(1, 0), -273.15f, 1e-4);
    EXPECT_NEAR(celsius->at<float>(1, 1), 37.5f, 1e-4);
  }
  cv::Mat floats(1, 1, CV_32FC1, cv::Scalar(21.25));
  const auto celsius =
      DecodeThermalImage(MakeImage("32FC1", floats), options, "/f");
  ASSERT_TRUE(celsius.ok());
  EXPECT_FLOAT_EQ(celsius->at<float>(0, 0), 21.25f);
}

TEST(ThermalDecodingTest, LinearScaleAndOffset) {
  proto::ThermalEncodingOptions options = BlackBody();
  options.set_kind(proto::ThermalEncodingOptions::LINEAR);
  options.set_linear_scale(0.5);
  options.set_linear_offset(-10.);
  cv::Mat eight(1, 2, CV_8UC1);
  eight.at<uint8_t>(0, 0) = 0;
  eight.at<uint8_t>(0, 1) = 255;
  const auto celsius =
      DecodeThermalImage(MakeImage("mono8", eight), options, "/cheap");
  ASSERT_TRUE(celsius.ok()) << celsius.status();
  EXPECT_FLOAT_EQ(celsius->at<float>(0, 0), -10.f);
  EXPECT_FLOAT_EQ(celsius->at<float>(0, 1), 117.5f);
  cv::Mat sixteen(1, 1, CV_16UC1, cv::Scalar(1000));
  const auto c16 =
      DecodeThermalImage(MakeImage("16UC1", sixteen), options, "/cheap");
  ASSERT_TRUE(c16.ok());
  EXPECT_FLOAT_EQ(c16->at<float>(0, 0), 490.f);
}

TEST(ThermalDecodingTest, ErrorsNameTopicAndEncoding) {
  proto::ThermalEncodingOptions options = BlackBody();
  const auto rgb = DecodeThermalImage(MakeImage("rgb8", cv::Mat(1, 1, CV_8UC3)),
                                      options, "/thermal/image");
  ASSERT_FALSE(rgb.ok());
  EXPECT_NE(rgb.status().message().find("/thermal/image"), std::string::npos);
  EXPECT_NE(rgb.status().message().find("rgb8"), std::string::npos);
  // 8-bit counts have no meaning without a LINEAR scale.
  const auto mono8 = DecodeThermalImage(
      MakeImage("mono8", cv::Mat(1, 1, CV_8UC1)), options, "/t");
  ASSERT_FALSE(mono8.ok());
  EXPECT_NE(mono8.status().message().find("LINEAR"), std::string::npos);
  // Pixels that do not match the encoding.
  EXPECT_FALSE(DecodeThermalImage(MakeImage("16UC1", cv::Mat(1, 1, CV_8UC1)),
                                  options, "/t")
                   .ok());
  // Planck on float pixels, and Planck without constants.
  auto planck = Planck(364058, 1, 1428, 1, -228, 1.);
  EXPECT_FALSE(DecodeThermalImage(MakeImage("32FC1", cv::Mat(1, 1, CV_32FC1)),
                                  planck, "/t")
                   .ok());
  planck.set_planck_r1(0.);
  const auto no_constants = DecodeThermalImage(
      MakeImage("16UC1", cv::Mat(1, 1, CV_16UC1)), planck, "/t");
  ASSERT_FALSE(no_constants.ok());
  EXPECT_NE(no_constants.status().message().find("planck_r1"),
            std::string::npos);
  auto linear = options;
  linear.set_kind(proto::ThermalEncodingOptions::LINEAR);
  linear.set_linear_scale(0.);
  EXPECT_FALSE(CheckThermalEncodingOptions(linear).ok());
}

TEST(ThermalDecodingTest, EmissivityCorrectionByStefanBoltzmann) {
  // By hand: a camera reads 25 degC off concrete of emissivity 0.93 that
  // reflects surroundings at 15 degC:
  //   T_obj = ((298.15^4 - 0.07 * 288.15^4) / 0.93)^(1/4) = 298.8631 K
  //         = 25.7131 degC.
  EXPECT_NEAR(ObjectCelsiusFromApparent(25., 0.93, 15.), 25.7131, 1e-4);
  // At the reflected temperature the emissivity does not matter; at
  // emissivity 1 nothing changes.
  EXPECT_NEAR(ObjectCelsiusFromApparent(15., 0.93, 15.), 15., 1e-9);
  EXPECT_NEAR(ObjectCelsiusFromApparent(31.4, 1., -5.), 31.4, 1e-9);
  // A reading darker than the reflection alone has no object temperature.
  EXPECT_TRUE(std::isnan(ObjectCelsiusFromApparent(-270., 0.5, 30.)));
  // The decoder applies it to centikelvin and float images.
  proto::ThermalEncodingOptions options = BlackBody();
  options.set_emissivity(0.93);
  options.set_reflected_temperature_celsius(15.);
  cv::Mat raw(1, 1, CV_16UC1, cv::Scalar(29815));  // 25 degC
  const auto celsius =
      DecodeThermalImage(MakeImage("16UC1", raw), options, "/lepton");
  ASSERT_TRUE(celsius.ok()) << celsius.status();
  EXPECT_NEAR(celsius->at<float>(0, 0), 25.7131f, 1e-3);
  cv::Mat floats(1, 1, CV_32FC1, cv::Scalar(25.));
  const auto from_float =
      DecodeThermalImage(MakeImage("32FC1", floats), options, "/f");
  ASSERT_TRUE(from_float.ok());
  EXPECT_NEAR(from_float->at<float>(0, 0), 25.7131f, 1e-3);
}

TEST(ThermalDecodingTest, EmissivityOutsideItsRangeIsAnError) {
  proto::ThermalEncodingOptions options = BlackBody();
  options.set_emissivity(0.);  // a proto left at its default
  const absl::Status status = CheckThermalEncodingOptions(options);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("emissivity must be in (0, 1]"),
            std::string::npos)
      << status;
  options.set_emissivity(1.2);
  EXPECT_FALSE(CheckThermalEncodingOptions(options).ok());
  options.set_emissivity(0.95);
  options.set_reflected_temperature_celsius(-300.);
  EXPECT_FALSE(CheckThermalEncodingOptions(options).ok());
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
