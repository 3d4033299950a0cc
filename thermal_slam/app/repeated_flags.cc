#include "thermal_slam/app/repeated_flags.h"

#include "gflags/gflags.h"

DEFINE_string(
    input, "",
    "run: an input file (ROS bag, CARMEN log, ...); give --input once per "
    "file, they are read in order.");

namespace thermal_slam {
namespace app {

std::vector<std::string> TakeRepeatedFlag(const std::string& name,
                                          std::vector<std::string>* arguments) {
  std::vector<std::string> values;
  std::vector<std::string> rest;
  const std::string with_value = "--" + name + "=";
  const std::string alone = "--" + name;
  for (size_t i = 0; i < arguments->size(); ++i) {
    const std::string& argument = (*arguments)[i];
    if (argument.rfind(with_value, 0) == 0) {
      values.push_back(argument.substr(with_value.size()));
    } else if (argument == alone && i + 1 < arguments->size()) {
      values.push_back((*arguments)[++i]);
    } else {
      rest.push_back(argument);
    }
  }
  *arguments = std::move(rest);
  return values;
}

std::vector<std::string>& InputFlagValues() {
  static auto* values = new std::vector<std::string>();
  return *values;
}

}  // namespace app
}  // namespace thermal_slam
