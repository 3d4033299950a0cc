# configuration_doc: writes docs/configuration.md from the comments of
# proto/*.proto and the shipped Lua defaults (configuration_doc.h).
#   build/bin/configuration_doc --output=docs/configuration.md
# (or `cmake --build build --target configuration_doc_update`) rewrites it; the
# test ConfigurationDoc.CommittedFileIsCurrent fails while it is stale.

# Every .proto of proto/ with its comments (the generated code has none).
file(GLOB_RECURSE configuration_doc_protos CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/proto/*.proto)
set(configuration_doc_descriptor_set
    ${CMAKE_CURRENT_BINARY_DIR}/options_descriptor_set.pb)
add_custom_command(
  OUTPUT ${configuration_doc_descriptor_set}
  COMMAND protobuf::protoc --proto_path=${CMAKE_SOURCE_DIR} --include_source_info
          --include_imports
          --descriptor_set_out=${configuration_doc_descriptor_set}
          ${configuration_doc_protos}
  DEPENDS ${configuration_doc_protos} protobuf::protoc
  COMMENT "protoc: descriptor set with comments for configuration_doc" VERBATIM)
add_custom_target(configuration_doc_descriptor_set
                  DEPENDS ${configuration_doc_descriptor_set})

add_library(thermal_slam_configuration_doc STATIC configuration_doc.cc)
target_link_libraries(thermal_slam_configuration_doc PUBLIC thermal_slam_common)
target_compile_options(thermal_slam_configuration_doc PRIVATE
                       ${THERMAL_SLAM_WARNINGS})

add_executable(configuration_doc configuration_doc_main.cc)
target_link_libraries(configuration_doc PRIVATE thermal_slam_configuration_doc)
target_compile_options(configuration_doc PRIVATE ${THERMAL_SLAM_WARNINGS})
target_compile_definitions(configuration_doc PRIVATE
  THERMAL_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  THERMAL_SLAM_CONFIGURATION_DOC_DESCRIPTOR_SET="${configuration_doc_descriptor_set}")
add_dependencies(configuration_doc configuration_doc_descriptor_set)

add_custom_target(configuration_doc_update
  COMMAND configuration_doc --output=${CMAKE_SOURCE_DIR}/docs/configuration.md
  COMMENT "configuration_doc: rewriting docs/configuration.md" VERBATIM)

if(THERMAL_SLAM_BUILD_TESTS)
  thermal_slam_add_test_binary(configuration_doc_tests
    ${CMAKE_CURRENT_SOURCE_DIR}/configuration_doc_test.cc
    thermal_slam_configuration_doc)
  target_compile_definitions(configuration_doc_tests PRIVATE
    THERMAL_SLAM_CONFIGURATION_DOC_DESCRIPTOR_SET="${configuration_doc_descriptor_set}")
  add_dependencies(configuration_doc_tests configuration_doc_descriptor_set)
endif()
