#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_REPEATED_FLAGS_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_REPEATED_FLAGS_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// gflags keeps only the last value of a flag given twice; `--input=A --input=B`
// must keep both. Before gflags parses the arguments, TakeRepeatedFlag removes
// every `--NAME=VALUE` / `--NAME VALUE` from 'arguments' and returns the values
// in order.
std::vector<std::string> TakeRepeatedFlag(const std::string& name,
                                          std::vector<std::string>* arguments);

// The values of --input given on the command line (set by main).
std::vector<std::string>& InputFlagValues();

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_REPEATED_FLAGS_H_
