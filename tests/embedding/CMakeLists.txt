# An example host project outside ThermalSLAM's build: it only finds the
# installed package. Configure with -DCMAKE_PREFIX_PATH=<install prefix>
# (scripts/embedding_test.sh builds and runs it against a fresh install).
cmake_minimum_required(VERSION 3.16)
project(thermal_slam_embedding_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(thermal_slam 0.2 REQUIRED)
message(STATUS "thermal_slam ${thermal_slam_VERSION}: configuration files in "
               "${thermal_slam_CONFIGURATION_DIR}")

add_executable(host host.cc)
target_link_libraries(host PRIVATE thermal_slam::thermal_slam)
target_compile_options(host PRIVATE -Wall -Wextra)
target_compile_definitions(host PRIVATE
  THERMAL_SLAM_CONFIGURATION_DIR="${thermal_slam_CONFIGURATION_DIR}")

# Live use: replays a recording through thermal_slam::LiveSlam at its recorded
# speed (tests/CMakeLists.txt builds the same file in-tree for the tests and
# tests/benchmarks/live_latency.sh).
add_executable(live_replay live_replay.cc)
target_link_libraries(live_replay PRIVATE thermal_slam::thermal_slam)
target_compile_options(live_replay PRIVATE -Wall -Wextra)
target_compile_definitions(live_replay PRIVATE
  THERMAL_SLAM_CONFIGURATION_DIR="${thermal_slam_CONFIGURATION_DIR}")
