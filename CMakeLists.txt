# ThermalSLAM: Cartographer-style 2D SLAM with a thermal plugin for concrete curing.
# One library per folder, linked in the dependency order of DESIGN.md:
#   proto <- common <- sensor <- {mapping, io} <- thermal_slam
cmake_minimum_required(VERSION 3.16)
# The version is kThermalSlamVersion in common/version.h (one place for the
# program, the state files and the installed package).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/common/version.h THERMAL_SLAM_VERSION_LINE
     REGEX "kThermalSlamVersion\\[\\] = \"[0-9]+\\.[0-9]+\\.[0-9]+\";")
if(NOT THERMAL_SLAM_VERSION_LINE MATCHES "\"([0-9]+\\.[0-9]+\\.[0-9]+)\"")
  message(FATAL_ERROR "common/version.h: no line "
          "'inline constexpr char kThermalSlamVersion[] = \"X.Y.Z\";'")
endif()
project(thermal_slam VERSION ${CMAKE_MATCH_1} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(THERMAL_SLAM_BUILD_TESTS "Build unit and integration tests" ON)
option(THERMAL_SLAM_BUILD_BENCHMARKS "Build benchmarks" ON)
# The libFuzzer targets of tests/fuzz: a separate build with clang (run.sh
# there makes it); every library is then compiled for coverage-guided fuzzing
# with the address and undefined-behaviour sanitizers.
option(THERMAL_SLAM_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(THERMAL_SLAM_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Assertions stay on (Eigen's bounds checks find bugs too).
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only")
endif()

# --- Dependencies: Debian 12 packages only (scripts/install_dependencies.sh). ---
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Protobuf REQUIRED)
find_package(absl REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(nanoflann REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.3)

# ROS 1 bag storage: Debian's rosbag_storage CMake config runs ament Python code and
# misses libraries, so the target is declared by hand (../shared/notes/rosbag.md).
add_library(thermal_slam_rosbag INTERFACE)
target_include_directories(thermal_slam_rosbag SYSTEM INTERFACE
  /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils
  /usr/include/rcutils /usr/include/ament_index_cpp)
target_link_libraries(thermal_slam_rosbag INTERFACE
  rosbag_storage roscpp_serialization rostime cpp_common console_bridge)

# Paths compiled into the program and the tests.
set(THERMAL_SLAM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "The shared/ folder with public data (tests and benchmarks only)")
get_filename_component(THERMAL_SLAM_SHARED_DIR "${THERMAL_SLAM_SHARED_DIR}" ABSOLUTE)

set(THERMAL_SLAM_WARNINGS -Wall -Wextra)
# CTest time limits (600 s per GoogleTest test, 900 s for the embedding test) are
# multiplied by this; scripts/sanitize.sh raises it (ASan makes tests slower).
set(THERMAL_SLAM_TEST_TIMEOUT_SCALE 1 CACHE STRING
    "Factor applied to every CTest time limit")
math(EXPR THERMAL_SLAM_GTEST_TIMEOUT "600 * ${THERMAL_SLAM_TEST_TIMEOUT_SCALE}")

# thermal_slam_add_module(NAME DIR [DEPS ...]): a static library from DIR's *.cc
# (recursively; *_test.cc, *_benchmark.cc and *_main.cc excluded) and, when tests are
# on, one test binary `NAME_tests` from DIR's *_test.cc files.
function(thermal_slam_add_module NAME DIR)
  cmake_parse_arguments(ARG "" "" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB_RECURSE all_sources CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/${DIR}/*.cc)
  set(lib_sources "")
  set(test_sources "")
  foreach(src ${all_sources})
    if(src MATCHES "_test\\.cc$")
      list(APPEND test_sources ${src})
    elseif(src MATCHES "(_benchmark|_main)\\.cc$")
    else()
      list(APPEND lib_sources ${src})
    endif()
  endforeach()
  if(lib_sources)
    add_library(thermal_slam_${NAME} STATIC ${lib_sources})
    target_include_directories(thermal_slam_${NAME} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}>)
    target_link_libraries(thermal_slam_${NAME} PUBLIC ${ARG_DEPS})
    target_compile_options(thermal_slam_${NAME} PRIVATE ${THERMAL_SLAM_WARNINGS})
    target_compile_definitions(thermal_slam_${NAME} PRIVATE
      THERMAL_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  else()  # a folder with headers only (so far)
    add_library(thermal_slam_${NAME} INTERFACE)
    target_link_libraries(thermal_slam_${NAME} INTERFACE ${ARG_DEPS})
  endif()
  if(THERMAL_SLAM_BUILD_TESTS AND test_sources)
    thermal_slam_add_test_binary(${NAME}_tests "${test_sources}"
      thermal_slam_${NAME} ${ARG_TEST_DEPS})
  endif()
endfunction()

# thermal_slam_add_test_binary(NAME SOURCES DEPS...): a GoogleTest binary whose tests
# are registered one by one with CTest.
function(thermal_slam_add_test_binary NAME SOURCES)
  add_executable(${NAME} ${SOURCES})
  target_link_libraries(${NAME} PRIVATE ${ARGN} GTest::gmock GTest::gtest_main)
  target_compile_options(${NAME} PRIVATE ${THERMAL_SLAM_WARNINGS})
  target_compile_definitions(${NAME} PRIVATE
    THERMAL_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    THERMAL_SLAM_SHARED_DIR="${THERMAL_SLAM_SHARED_DIR}"
    THERMAL_SLAM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(${NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
    ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${NAME} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${THERMAL_SLAM_GTEST_TIMEOUT})
endfunction()

if(THERMAL_SLAM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(proto)
thermal_slam_add_module(common common
  DEPS thermal_slam_proto Eigen3::Eigen absl::status absl::statusor absl::strings
       absl::str_format absl::synchronization absl::time absl::flat_hash_map
       absl::flat_hash_set PkgConfig::LUA glog::glog nanoflann::nanoflann
       Threads::Threads)
thermal_slam_add_module(sensor sensor
  DEPS thermal_slam_common opencv_core opencv_imgproc opencv_calib3d
  TEST_DEPS opencv_imgcodecs)
thermal_slam_add_module(mapping mapping
  DEPS thermal_slam_sensor Ceres::ceres)
# MCAP chunk compression and nettle's SHA-256: by library name (like the ROS
# bag libraries), so the installed package needs no find module for them.
thermal_slam_add_module(io io
  DEPS thermal_slam_sensor thermal_slam_rosbag opencv_imgcodecs ZLIB::ZLIB
       SQLite::SQLite3 zstd lz4 nettle)
thermal_slam_add_module(thermal_slam thermal_slam
  DEPS thermal_slam_mapping thermal_slam_io nanoflann::nanoflann gflags)

add_executable(thermal_slam_program thermal_slam/thermal_slam_main.cc)
set_target_properties(thermal_slam_program PROPERTIES OUTPUT_NAME thermal_slam)
target_link_libraries(thermal_slam_program PRIVATE thermal_slam_thermal_slam)
target_compile_options(thermal_slam_program PRIVATE ${THERMAL_SLAM_WARNINGS})

# docs/configuration.md's generator and its staleness test.
add_subdirectory(scripts/configuration_doc)

if(THERMAL_SLAM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(THERMAL_SLAM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install: headers, libraries, program, configuration files, CMake
# package and pkg-config file (docs/embedding.md).
include(cmake/ThermalSlamInstall.cmake)
