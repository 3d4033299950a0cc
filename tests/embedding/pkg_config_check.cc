// Links the installed libraries through pkg-config (`pkg-config --cflags --libs
// thermal_slam`, no CMake): loads the robot file given on the command line
// from the installed configuration folder and prints its name and laser topic.
//
// Usage: pkg_config_check CONFIGURATION_DIR ROBOT.lua

#include <iostream>

#include "common/lua_configuration.h"
#include "common/version.h"
#include "proto/thermal_slam_options.pb.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " CONFIGURATION_DIR ROBOT.lua\n";
    return 1;
  }
  const thermal_slam::common::ConfigurationFileResolver resolver({argv[1]});
  thermal_slam::proto::ThermalSlamOptions options;
  const absl::Status status =
      thermal_slam::common::LoadLuaConfiguration(resolver, argv[2], &options);
  if (!status.ok()) {
    std::cerr << status.message() << "\n";
    return 1;
  }
  std::cout << "thermal_slam " << thermal_slam::common::kThermalSlamVersion
            << ": robot " << options.robot_name() << ", laser on "
            << options.sensors().laser().topic() << "\n";
  return 0;
}
