# Every .proto under proto/ is compiled with the system protoc into one library.
# Generated headers are included as "proto/NAME.pb.h".
file(GLOB_RECURSE proto_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/proto/*.proto)
set(generated_sources "")
foreach(proto_file ${proto_files})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${proto_file})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  set(pb_cc ${CMAKE_BINARY_DIR}/${stem}.pb.cc)
  set(pb_h ${CMAKE_BINARY_DIR}/${stem}.pb.h)
  add_custom_command(
    OUTPUT ${pb_cc} ${pb_h}
    COMMAND protobuf::protoc --proto_path=${CMAKE_SOURCE_DIR}
            --cpp_out=${CMAKE_BINARY_DIR} ${proto_file}
    DEPENDS ${proto_file} protobuf::protoc
    COMMENT "protoc ${rel}" VERBATIM)
  list(APPEND generated_sources ${pb_cc})
  list(APPEND generated_headers ${pb_h})
endforeach()
# Generate every header before compiling any .pb.cc (they import each other).
add_custom_target(thermal_slam_proto_generate DEPENDS ${generated_sources} ${generated_headers})
add_library(thermal_slam_proto STATIC ${generated_sources})
add_dependencies(thermal_slam_proto thermal_slam_proto_generate)
target_include_directories(thermal_slam_proto PUBLIC
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}>)
target_link_libraries(thermal_slam_proto PUBLIC protobuf::libprotobuf)
