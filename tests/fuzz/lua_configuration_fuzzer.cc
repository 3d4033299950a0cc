// Fuzzes the Lua configuration loader (common/lua_configuration.h): Lua code
// that returns a table, converted into ThermalSlamOptions by reflection.
// `include` resolves through the shipped configuration_files/.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/lua_configuration.h"
#include "proto/thermal_slam_options.pb.h"
#include "tests/fuzz/lua_sandbox.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const thermal_slam::common::ConfigurationFileResolver resolver =
      thermal_slam::common::MakeConfigurationFileResolver("");
  const std::string code =
      thermal_slam::fuzz::kLuaSandboxPrelude +
      std::string(reinterpret_cast<const char*>(data), size);
  thermal_slam::proto::ThermalSlamOptions options;
  // Any error is fine; a crash, leak or undefined behaviour is not.
  (void)thermal_slam::common::LoadLuaConfigurationFromString(
      resolver, code, "fuzz.lua", &options);
  return 0;
}
