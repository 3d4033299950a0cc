// Fuzzes the simulator's scenario loader (sensor/simulation/scenario.h): a
// scenario file (Lua; `include "scenarios/scenario_defaults.lua"` resolves in
// the shipped configuration_files/), loaded and validated.

#include <cstddef>
#include <cstdint>
#include <string>

#include "common/lua_configuration.h"
#include "sensor/simulation/scenario.h"
#include "tests/fuzz/fuzz_input_file.h"
#include "tests/fuzz/lua_sandbox.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const thermal_slam::common::ConfigurationFileResolver resolver =
      thermal_slam::common::MakeConfigurationFileResolver("");
  static thermal_slam::fuzz::FuzzInputFile file("fuzz_scenario.lua");
  const std::string code =
      thermal_slam::fuzz::kLuaSandboxPrelude +
      std::string(reinterpret_cast<const char*>(data), size);
  (void)thermal_slam::sensor::simulation::LoadScenario(
      resolver,
      file.Write(reinterpret_cast<const uint8_t*>(code.data()), code.size()));
  return 0;
}
