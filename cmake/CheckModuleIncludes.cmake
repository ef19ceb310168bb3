# cmake -DSOURCE_DIR=<repo> -P cmake/CheckModuleIncludes.cmake
# Fails when a header or source of a module includes a vsnav module that VsnavLayers.cmake does not
# allow it (an arrow pointing up DESIGN.md's module list). Run by ctest as Layering.IncludesPointDownwards.
cmake_minimum_required(VERSION 3.25)
include("${CMAKE_CURRENT_LIST_DIR}/VsnavLayers.cmake")

set(violations "")
foreach(module IN LISTS vsnav_layers)
  set(allowed ${module} ${vsnav_layer_${module}})
  file(GLOB_RECURSE files "${SOURCE_DIR}/include/vsnav/${module}/*" "${SOURCE_DIR}/src/${module}/*")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]vsnav/[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]vsnav/([a-z_]+)/.*" "\\1" used "${line}")
      if(NOT used IN_LIST allowed)
        file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
        string(APPEND violations "  ${relative}: includes vsnav/${used}/ (module ${module} may use: ${allowed})\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "Includes against DESIGN.md's module order:\n${violations}")
endif()
message(STATUS "every module includes only the modules below it")
