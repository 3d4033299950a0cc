# libFuzzer targets, one per parser (tests/fuzz/run.sh
# builds and runs them). Only with -DTHERMAL_SLAM_BUILD_FUZZERS=ON and clang:
# the top-level CMakeLists.txt then instruments every library for coverage and
# the address and undefined-behaviour sanitizers.
set(fuzzers carmen_line lua_configuration mcap_reader ply ros2_messages
    rosbag2_db3 rosbag2_metadata rosbag_file rosbag_message_conversion
    scenario site_database state_file)

# The state reader needs a few files of mapping/ and thermal_slam/; building
# those libraries whole (Ceres, OpenCV, 86 files) would take most of the fuzz
# build's time on CI. pose_graph_state.cc also holds the pose graph's save and
# restore, which the reader does not use: the linker drops them
# (--gc-sections; lld, as GNU ld keeps them for the coverage tables), so the
# pose graph itself need not be built.
add_library(thermal_slam_fuzz_state STATIC
  ${CMAKE_SOURCE_DIR}/mapping/map_frame.cc
  ${CMAKE_SOURCE_DIR}/mapping/map_limits.cc
  ${CMAKE_SOURCE_DIR}/mapping/probability_grid.cc
  ${CMAKE_SOURCE_DIR}/mapping/probability_values.cc
  ${CMAKE_SOURCE_DIR}/mapping/range_data_inserter_2d.cc
  ${CMAKE_SOURCE_DIR}/mapping/submap_2d.cc
  ${CMAKE_SOURCE_DIR}/mapping/pose_graph_state.cc
  ${CMAKE_SOURCE_DIR}/thermal_slam/state/state_file.cc
  ${CMAKE_SOURCE_DIR}/thermal_slam/thermal/thermal_state.cc
  ${CMAKE_SOURCE_DIR}/thermal_slam/thermal/thermal_state_packing.cc)
target_include_directories(thermal_slam_fuzz_state PUBLIC ${CMAKE_SOURCE_DIR}
  ${CMAKE_BINARY_DIR})
target_link_libraries(thermal_slam_fuzz_state PUBLIC thermal_slam_io
  Ceres::ceres)
target_compile_options(thermal_slam_fuzz_state PRIVATE -ffunction-sections)

add_custom_target(thermal_slam_fuzzers)
foreach(name ${fuzzers})
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE thermal_slam_io)
  target_compile_options(${name}_fuzzer PRIVATE ${THERMAL_SLAM_WARNINGS})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(thermal_slam_fuzzers ${name}_fuzzer)
endforeach()
target_link_libraries(state_file_fuzzer PRIVATE thermal_slam_fuzz_state)
target_link_options(state_file_fuzzer PRIVATE -fuse-ld=lld -Wl,--gc-sections)
