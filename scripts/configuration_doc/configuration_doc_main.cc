// configuration_doc: writes docs/configuration.md from the comments of
// proto/*.proto and the shipped Lua defaults (configuration_doc.h).
//
// Usage: configuration_doc [--output=FILE] [--descriptor_set=FILE]
//                          [--configuration_directory=DIR]
// Without --output the document goes to stdout. The defaults are the build's
// descriptor set and the source tree's configuration_files/; under `bazel
// run` a relative --output is taken from the workspace's top folder.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "scripts/configuration_doc/configuration_doc.h"

namespace {

constexpr char kUsage[] =
    "usage: configuration_doc [--output=FILE] [--descriptor_set=FILE] "
    "[--configuration_directory=DIR]\n";

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  std::string descriptor_set = THERMAL_SLAM_CONFIGURATION_DOC_DESCRIPTOR_SET;
  std::string configuration_directory =
      std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (absl::StartsWith(argument, "--output=")) {
      output = argument.substr(std::string("--output=").size());
    } else if (absl::StartsWith(argument, "--descriptor_set=")) {
      descriptor_set = argument.substr(std::string("--descriptor_set=").size());
    } else if (absl::StartsWith(argument, "--configuration_directory=")) {
      configuration_directory =
          argument.substr(std::string("--configuration_directory=").size());
    } else {
      std::cerr << "configuration_doc: unknown argument '" << argument << "'\n"
                << kUsage;
      return 1;
    }
  }
  const char* workspace = std::getenv("BUILD_WORKSPACE_DIRECTORY");
  if (!output.empty() && workspace != nullptr &&
      std::filesystem::path(output).is_relative()) {
    output = (std::filesystem::path(workspace) / output).string();
  }

  namespace doc = thermal_slam::configuration_doc;
  const absl::StatusOr<doc::DescriptorSet> set =
      doc::LoadDescriptorSet(descriptor_set);
  if (!set.ok()) {
    std::cerr << set.status().message() << "\n";
    return 1;
  }
  const absl::StatusOr<std::string> text = doc::GenerateConfigurationDoc(
      *set->pool, doc::ThermalSlamSpec(set->files),
      thermal_slam::common::ConfigurationFileResolver(
          {configuration_directory}));
  if (!text.ok()) {
    std::cerr << text.status().message() << "\n";
    return 1;
  }
  if (output.empty()) {
    std::cout << *text;
    return 0;
  }
  std::ofstream stream(output, std::ios::binary | std::ios::trunc);
  stream << *text;
  stream.close();
  if (!stream) {
    std::cerr << output << ": cannot write\n";
    return 1;
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
