// `thermal_slam run` with thermal.enabled but a camera that gives no usable
// image: a warning ends the summary (topic, images, why, what to set), the
// outputs are written, and the exit code is 1 unless --allow_missing_thermal.

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kWarning[] = "warning: thermal camera: ";

// tests/python/write_test_bag.py's bag in DIR/NAME.
std::string WriteTestBag(const std::string& dir, const std::string& name,
                         const std::string& extra_arguments) {
  const std::string path = dir + "/" + name;
  const testing::ProgramResult written = testing::RunCommand(
      std::string("/usr/bin/python3 ") + THERMAL_SLAM_SOURCE_DIR +
      "/tests/python/write_test_bag.py " + path + " none 100 " +
      extra_arguments);
  EXPECT_EQ(written.exit_code, 0) << written.output;
  return path;
}

// A robot file that includes the shipped sim_robot.lua (camera on
// /thermal/image_raw) and adds 'lines'.
std::string WriteRobot(const std::string& dir, const std::string& lines) {
  std::ofstream(dir + "/robot.lua") << "include \"sim_robot.lua\"\n"
                                    << lines << "\nreturn options\n";
  return dir;
}

testing::ProgramResult RunOnBag(const std::string& config,
                                const std::string& bag, const std::string& out,
                                const std::string& extra_flags = "") {
  return testing::RunThermalSlam(
      "run --progress=false --configuration_directory=" + config +
      " --configuration_basename=robot.lua --input=" + bag +
      " --output_dir=" + out + " " + extra_flags);
}

void ExpectOutputsWritten(const std::string& out) {
  for (const char* name :
       {"state.pbstream", "trajectory.tum", "map.png", "map.pgm", "map.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
}

// The program's stdout and stderr are one stream: the warning is the summary's
// last line, before glog's lines on stderr.
std::string SummaryOnly(const std::string& output) {
  std::string summary;
  size_t start = 0;
  while (start < output.size()) {
    size_t end = output.find('\n', start);
    if (end == std::string::npos) end = output.size();
    const std::string line = output.substr(start, end - start);
    // glog: "I20250101 12:00:00.000000 1234 file.cc:12] ...".
    if (!(line.size() > 1 &&
          std::string("IWEF").find(line[0]) != std::string::npos &&
          std::isdigit(static_cast<unsigned char>(line[1])))) {
      summary += line + "\n";
    }
    start = end + 1;
  }
  return summary;
}

TEST(ThermalCameraWarningTest, Rgb8ImagesOnlyWarnAndExitOne) {
  const std::string dir = testing::MakeTemporaryDirectory("thermal_warning");
  const std::string bag = WriteTestBag(dir, "rgb8.bag", "--rgb8_images");
  const std::string config = WriteRobot(dir, "");
  const testing::ProgramResult result = RunOnBag(config, bag, dir + "/out");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(
      SummaryOnly(result.output),
      EndsWith("warning: thermal camera: 2 images arrived on "
               "/thermal/image_raw, none usable (2 unsupported encoding "
               "'rgb8' (expected 16UC1, mono16, 32FC1, mono8 or 8UC1)), so "
               "there is no thermal map. Record the camera's radiometric "
               "image (16UC1/mono16 centikelvin, 32FC1 degrees Celsius, or "
               "mono8/8UC1 counts scaled by sensors.thermal_camera.encoding), "
               "not a colour rendering; or set thermal.enabled = false for a "
               "robot without a thermal camera. --allow_missing_thermal lets "
               "such a run exit 0.\n"))
      << result.output;
  ExpectOutputsWritten(dir + "/out");

  const testing::ProgramResult allowed =
      RunOnBag(config, bag, dir + "/allowed", "--allow_missing_thermal");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_THAT(allowed.output, HasSubstr(kWarning));
  ExpectOutputsWritten(dir + "/allowed");
}

TEST(ThermalCameraWarningTest, NoMessageOnTheCameraTopic) {
  const std::string dir = testing::MakeTemporaryDirectory("thermal_silent");
  const std::string bag = WriteTestBag(dir, "test.bag", "");
  const std::string config = WriteRobot(
      dir, "options.sensors.thermal_camera.image_topic = \"/flir/image\"");
  const testing::ProgramResult result = RunOnBag(config, bag, dir + "/out");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(SummaryOnly(result.output),
              EndsWith("warning: thermal camera: no message arrived on "
                       "/flir/image, so there is no thermal map. Set "
                       "sensors.thermal_camera.image_topic to the topic of "
                       "the camera's images; or set thermal.enabled = false "
                       "for a robot without a thermal camera. "
                       "--allow_missing_thermal lets such a run exit 0.\n"))
      << result.output;
  ExpectOutputsWritten(dir + "/out");
}

TEST(ThermalCameraWarningTest, NoWarningWithoutThePluginOrWithAGoodImage) {
  const std::string dir = testing::MakeTemporaryDirectory("thermal_quiet");
  const std::string rgb8 = WriteTestBag(dir, "rgb8.bag", "--rgb8_images");
  const std::string off = dir + "/off";
  std::filesystem::create_directories(off);
  WriteRobot(off, "options.thermal.enabled = false");
  const testing::ProgramResult without = RunOnBag(off, rgb8, dir + "/out_off");
  EXPECT_EQ(without.exit_code, 0) << without.output;
  EXPECT_THAT(without.output, Not(HasSubstr(kWarning)));
  // One 16UC1 image arrives (and no scan becomes a node): nothing to warn of.
  const std::string good = WriteTestBag(dir, "test.bag", "");
  const testing::ProgramResult with =
      RunOnBag(WriteRobot(dir, ""), good, dir + "/out_good");
  EXPECT_EQ(with.exit_code, 0) << with.output;
  EXPECT_THAT(with.output, Not(HasSubstr(kWarning)));
}

}  // namespace
}  // namespace thermal_slam
