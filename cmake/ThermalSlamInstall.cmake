# `cmake --install`: the public headers (include/thermal_slam/, the include root
# a host adds), the static libraries with an exported CMake package
# (find_package(thermal_slam) -> thermal_slam::thermal_slam), a pkg-config file,
# the program and the shipped configuration files. docs/embedding.md describes
# the public API.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(${CMAKE_SOURCE_DIR}/cmake/ThermalSlamPublicHeaders.cmake)

set(THERMAL_SLAM_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/thermal_slam)
set(THERMAL_SLAM_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/thermal_slam)
# The program looks for its configuration files at ../share/... next to bin/
# (common/lua_configuration.cc, ShippedConfigurationDirectory()).
set(THERMAL_SLAM_INSTALL_CONFIGURATION_DIR
    ${CMAKE_INSTALL_DATADIR}/thermal_slam/configuration_files)

# --- Public headers: these roots and everything of ours they include. ---
set(THERMAL_SLAM_PUBLIC_HEADER_ROOTS
  common/lua_configuration.h
  common/version.h
  io/builtin_sources.h
  mapping/map_builder.h
  mapping/map_frame.h
  mapping/pose_graph_state.h
  proto/state.pb.h
  proto/thermal_slam_options.pb.h
  sensor/camera_calibration.h
  sensor/camera_model.h
  sensor/imu_data.h
  sensor/laser_scan.h
  sensor/odometry_data.h
  sensor/range_data.h
  sensor/sensor_message.h
  sensor/sensor_source.h
  sensor/simulation/scenario.h
  sensor/simulation/simulator.h
  sensor/source_report.h
  sensor/thermal_decoding.h
  sensor/thermal_image.h
  thermal_slam/live/live_slam.h
  thermal_slam/state/state_builder.h
  thermal_slam/state/state_file.h
  thermal_slam/thermal/thermal_map.h
  thermal_slam/thermal/thermal_map_builder.h
  thermal_slam/thermal/thermal_map_export.h
  thermal_slam/thermal/thermal_plugin.h)
thermal_slam_public_headers(THERMAL_SLAM_PUBLIC_HEADERS
                            ${THERMAL_SLAM_PUBLIC_HEADER_ROOTS})
foreach(header IN LISTS THERMAL_SLAM_PUBLIC_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  if(header MATCHES "^proto/(.+)\\.pb\\.h$")
    # The generated header and the schema it comes from.
    install(FILES ${CMAKE_BINARY_DIR}/${header}
                  ${CMAKE_SOURCE_DIR}/proto/${CMAKE_MATCH_1}.proto
            DESTINATION ${THERMAL_SLAM_INSTALL_INCLUDE_DIR}/${dir})
  else()
    install(FILES ${CMAKE_SOURCE_DIR}/${header}
            DESTINATION ${THERMAL_SLAM_INSTALL_INCLUDE_DIR}/${dir})
  endif()
endforeach()

# --- Libraries: exported as thermal_slam::<folder>, the top one as
# thermal_slam::thermal_slam (it links all others). ---
set(THERMAL_SLAM_INSTALLED_LIBRARIES
  thermal_slam_proto thermal_slam_common thermal_slam_sensor
  thermal_slam_mapping thermal_slam_io thermal_slam_thermal_slam
  thermal_slam_rosbag)
foreach(library IN LISTS THERMAL_SLAM_INSTALLED_LIBRARIES)
  string(REGEX REPLACE "^thermal_slam_" "" export_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
install(TARGETS ${THERMAL_SLAM_INSTALLED_LIBRARIES}
  EXPORT thermal_slamTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${THERMAL_SLAM_INSTALL_INCLUDE_DIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/configuration_files/
        DESTINATION ${THERMAL_SLAM_INSTALL_CONFIGURATION_DIR})

# --- CMake package. ---
install(EXPORT thermal_slamTargets NAMESPACE thermal_slam::
        DESTINATION ${THERMAL_SLAM_INSTALL_CMAKE_DIR})
configure_package_config_file(
  ${CMAKE_SOURCE_DIR}/cmake/thermal_slamConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/thermal_slamConfig.cmake
  INSTALL_DESTINATION ${THERMAL_SLAM_INSTALL_CMAKE_DIR}
  PATH_VARS THERMAL_SLAM_INSTALL_CONFIGURATION_DIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor release may change the API.
write_basic_package_version_file(
  ${CMAKE_BINARY_DIR}/cmake/thermal_slamConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/thermal_slamConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/thermal_slamConfigVersion.cmake
        DESTINATION ${THERMAL_SLAM_INSTALL_CMAKE_DIR})

# --- pkg-config: relocatable (the prefix is found from the .pc file's place).
# Dependencies without a usable .pc file (Ceres, ROS bag storage) are linked
# by name; the libraries are static, so their dependencies are public. ---
file(RELATIVE_PATH THERMAL_SLAM_PC_PREFIX_FROM_PC_DIR
     /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" THERMAL_SLAM_PC_PREFIX_FROM_PC_DIR
       "${THERMAL_SLAM_PC_PREFIX_FROM_PC_DIR}")
string(JOIN " " THERMAL_SLAM_PC_REQUIRES
  protobuf eigen3 lua5.3 opencv4 libglog gflags sqlite3 zlib libzstd liblz4
  nettle nanoflann
  absl_status absl_statusor absl_strings absl_str_format absl_synchronization
  absl_time absl_flat_hash_map absl_flat_hash_set
  roscpp_serialization rostime cpp_common console_bridge)
set(THERMAL_SLAM_PC_CFLAGS "")
string(JOIN " " THERMAL_SLAM_PC_LIBS
  -lthermal_slam_thermal_slam -lthermal_slam_mapping -lthermal_slam_io
  -lthermal_slam_sensor -lthermal_slam_common -lthermal_slam_proto
  -lceres -lrosbag_storage -lpthread)
configure_file(${CMAKE_SOURCE_DIR}/thermal_slam.pc.in
               ${CMAKE_BINARY_DIR}/thermal_slam.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/thermal_slam.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# --- The program. ---
install(TARGETS thermal_slam_program RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# --- CTest: install into a temporary prefix, build and run the example host
# against it (about 1-2 minutes once this tree is built). ---
if(THERMAL_SLAM_BUILD_TESTS)
  add_test(NAME embedding_test
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/embedding_test.sh
                   ${CMAKE_BINARY_DIR})
  math(EXPR embedding_timeout "900 * ${THERMAL_SLAM_TEST_TIMEOUT_SCALE}")
  set_tests_properties(embedding_test PROPERTIES TIMEOUT ${embedding_timeout}
                       LABELS embedding)
endif()
