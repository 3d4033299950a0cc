# Integration tests (tests/*_test.cc, one binary) and benchmarks (tests/benchmarks).
file(GLOB integration_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cc
     ${CMAKE_SOURCE_DIR}/tests/testing/*.cc)
add_library(thermal_slam_testing INTERFACE)
target_compile_definitions(thermal_slam_testing INTERFACE
  THERMAL_SLAM_PROGRAM="$<TARGET_FILE:thermal_slam_program>")
thermal_slam_add_test_binary(integration_tests "${integration_sources}"
  thermal_slam_thermal_slam thermal_slam_testing)
add_dependencies(integration_tests thermal_slam_program)

# The live replay example of tests/embedding/ (built there against the
# installed package by scripts/embedding_test.sh), built in-tree for
# tests/live_run_test.cc and tests/benchmarks/live_latency.sh.
add_executable(live_replay ${CMAKE_SOURCE_DIR}/tests/embedding/live_replay.cc)
target_link_libraries(live_replay PRIVATE thermal_slam_thermal_slam)
target_compile_options(live_replay PRIVATE ${THERMAL_SLAM_WARNINGS})
target_compile_definitions(live_replay PRIVATE
  THERMAL_SLAM_CONFIGURATION_DIR="${CMAKE_SOURCE_DIR}/configuration_files")
set_target_properties(live_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY
  ${CMAKE_BINARY_DIR}/tests)
add_dependencies(integration_tests live_replay)

if(THERMAL_SLAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB benchmark_sources CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/tests/benchmarks/*_benchmark.cc)
  foreach(src ${benchmark_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE thermal_slam_thermal_slam benchmark::benchmark)
    target_compile_options(${name} PRIVATE ${THERMAL_SLAM_WARNINGS})
    target_compile_definitions(${name} PRIVATE
      THERMAL_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      THERMAL_SLAM_SHARED_DIR="${THERMAL_SLAM_SHARED_DIR}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
      ${CMAKE_BINARY_DIR}/benchmarks)
  endforeach()
endif()

# The soak benchmark's sampler and report on a 60 s recording (~20 s; the
# benchmark itself, 2 h of recording, is not a test).
add_test(NAME soak_benchmark_smoke
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/benchmarks/soak_benchmark_smoke.sh
                 $<TARGET_FILE:thermal_slam_program> ${CMAKE_BINARY_DIR}/soak_smoke)
math(EXPR soak_smoke_timeout "120 * ${THERMAL_SLAM_TEST_TIMEOUT_SCALE}")
set_tests_properties(soak_benchmark_smoke PROPERTIES TIMEOUT ${soak_smoke_timeout}
                     LABELS benchmark_smoke)
