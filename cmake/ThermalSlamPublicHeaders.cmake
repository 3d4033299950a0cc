# thermal_slam_public_headers(OUT_VAR ROOT...): the project headers a host needs
# when it includes the ROOT headers: the roots and, transitively, every header of
# this repository they include ("folder/x.h"), plus for a generated
# "proto/NAME.pb.h" the .proto files it is generated from and what they import.
# Results are paths relative to the source tree: headers as they are included,
# .proto files as proto/NAME.proto (the caller maps proto/NAME.pb.h to the build
# tree). System headers ("Eigen/Core", "absl/...") are not followed.
#
# Every scanned file becomes a configure dependency, so a public header that
# gains an include re-runs CMake and the install set follows it.
function(thermal_slam_public_headers OUT_VAR)
  set(pending ${ARGN})
  set(found "")
  set(scanned "")
  while(pending)
    list(POP_FRONT pending header)
    if(header IN_LIST found)
      continue()
    endif()
    list(APPEND found ${header})
    if(header MATCHES "^proto/(.+)\\.pb\\.h$")
      set(file "${CMAKE_SOURCE_DIR}/proto/${CMAKE_MATCH_1}.proto")
      set(pattern "^[ \t]*import[ \t]+\"([^\"]+)\\.proto\"")
      set(suffix ".pb.h")
    else()
      set(file "${CMAKE_SOURCE_DIR}/${header}")
      set(pattern "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(suffix "")
    endif()
    if(NOT EXISTS "${file}")
      # A warning, not an error: a renamed header must not stop everyone's
      # build; scripts/embedding_test.sh fails on the incomplete install.
      message(WARNING "public header '${header}': ${file} does not exist; "
                      "not installed (update cmake/ThermalSlamInstall.cmake)")
      list(REMOVE_ITEM found ${header})
      continue()
    endif()
    list(APPEND scanned "${file}")
    file(STRINGS "${file}" lines REGEX "${pattern}")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "${pattern}" ignored "${line}")
      set(included "${CMAKE_MATCH_1}${suffix}")
      # Only headers of this repository: rooted at one of its top folders.
      if(included MATCHES "^(proto|common|sensor|mapping|io|thermal_slam)/")
        list(APPEND pending "${included}")
      endif()
    endforeach()
  endwhile()
  foreach(header IN LISTS found)
    if(header MATCHES "(^|/)(testing|app)/|_test\\.h$")
      message(WARNING "public header set reaches the internal header "
                      "'${header}'; it is installed, but a public header "
                      "should not include it")
    endif()
  endforeach()
  set_property(DIRECTORY "${CMAKE_SOURCE_DIR}" APPEND PROPERTY
               CMAKE_CONFIGURE_DEPENDS ${scanned})
  list(SORT found)
  set(${OUT_VAR} ${found} PARENT_SCOPE)
endfunction()
